#pragma once
// Subcommands of patchwork-cli. Each takes its own arguments (after the subcommand name) and
// returns the process exit status. Every failure is a core::Error; main maps its kind to the
// exit status and prints it, in one place.
#include <QStringList>

#include <string>

namespace core {
class Scene;
}

namespace cli {

enum ExitStatus { kSuccess = 0, kBadInput = 1, kBadUsage = 2 };

int runInfo(const QStringList& args);
int runConvert(const QStringList& args);
int runEval(const QStringList& args);
int runRender(const QStringList& args);
int runExport(const QStringList& args);
int runCompare(const QStringList& args);

// Reads a scene, printing the reader's warnings to stderr.
core::Scene loadScene(const QString& path);

} // namespace cli
