#pragma once
// Subcommands of patchwork-cli. Each takes its own arguments (after the subcommand name) and
// returns the process exit status. Every failure is a core::Error; main maps its kind to the
// exit status and prints it, in one place.
#include "patchwork/io/SceneFile.h"

#include <QStringList>

#include <string>

namespace cli {

enum ExitStatus { kSuccess = 0, kBadInput = 1, kBadUsage = 2 };

int runInfo(const QStringList& args);
int runConvert(const QStringList& args);
int runEval(const QStringList& args);
int runRender(const QStringList& args);
int runExport(const QStringList& args);
int runCompare(const QStringList& args);
int runMake(const QStringList& args);
int runAnalyze(const QStringList& args);
int runStitch(const QStringList& args);

// Reads a scene (s3d, STEP or IGES), printing the reader's warnings to stderr.
core::Scene loadScene(const QString& path);
// The same with what the file said (warnings printed), its format and length unit.
io::LoadedScene loadSceneFile(const QString& path);

} // namespace cli
