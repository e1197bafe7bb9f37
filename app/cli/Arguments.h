#pragma once
// The one way patchwork-cli commands read their arguments: QCommandLineParser with --help,
// positional files and typed, range-checked values. Every problem is a core::Error of kind
// Usage naming the option (main turns it into exit status 2 and a pointer to --help).
#include "patchwork/core/Evaluator.h"
#include "patchwork/render/RenderSettings.h"

#include <QCommandLineParser>
#include <QStringList>

#include <utility>

namespace cli {

class Arguments {
public:
    Arguments(const QString& command, const QString& description);

    // Required positional arguments, in order.
    void positional(const QString& name, const QString& description);
    // Instead: one or more positional arguments of one kind ("TILE...").
    void positionals(const QString& name, const QString& description);
    QStringList files() const { return m_parser.positionalArguments(); }
    void option(const QCommandLineOption& option) { m_parser.addOption(option); }
    void options(const QList<QCommandLineOption>& options) { m_parser.addOptions(options); }

    // Parses; false when --help was asked for (the help has been printed then).
    bool parse(const QStringList& args);

    QString file(int index) const { return m_parser.positionalArguments().at(index); }
    bool isSet(const QString& name) const { return m_parser.isSet(name); }
    QString value(const QString& name) const { return m_parser.value(name); }
    QString required(const QString& name, const QString& spelling) const;

    int integer(const QString& name, int lo, int hi) const;
    double number(const QString& name, double lo, double hi) const;
    std::pair<int, int> size(const QString& name, int limit) const; // "WxH"
    core::EvaluatorKind evaluator() const;                          // --evaluator
    render::Method method() const;                                  // --method

    // Help text for an option with its default: "Steps per knot span (default 8)."
    static QString withDefault(const QString& text, const QString& value);

private:
    QString m_command;
    int m_positionals = 0;
    bool m_many = false;
    QCommandLineParser m_parser;
};

// The --evaluator option every evaluating command takes, its default from core.
QCommandLineOption evaluatorOption();

} // namespace cli
