#pragma once
// Subcommands of patchwork-cli. Each takes its own arguments (after the subcommand name) and
// returns the process exit status; failures print to stderr.
#include <QStringList>

#include <stdexcept>
#include <string>
#include <utility>

namespace core {
class Scene;
}

namespace cli {

enum ExitStatus { kSuccess = 0, kBadInput = 1, kBadUsage = 2 };

// Wrong arguments: main prints the message and the subcommand's usage, exits with kBadUsage.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad input data (file contents, values): main prints the message, exits with kBadInput.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

int runInfo(const QStringList& args);
int runConvert(const QStringList& args);
int runEval(const QStringList& args);
int runRender(const QStringList& args);
int runExport(const QStringList& args);
int runCompare(const QStringList& args);

// Shared helpers.
core::Scene loadScene(const QString& path); // prints reader warnings; throws InputError
void saveTextAtomically(const QString& path, const std::string& text); // QSaveFile; InputError
// "WxH" with both in 1..limit; UsageError otherwise.
std::pair<int, int> parseSize(const QString& text, int limit);

} // namespace cli
