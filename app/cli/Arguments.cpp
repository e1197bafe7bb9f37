#include "Arguments.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"

#include <cmath>
#include <cstdio>

namespace cli {

namespace {

std::string flag(const QString& name) {
    return "--" + name.toStdString();
}

} // namespace

Arguments::Arguments(const QString& command, const QString& description) : m_command(command) {
    m_parser.setApplicationDescription(description);
    m_parser.addHelpOption();
}

void Arguments::positional(const QString& name, const QString& description) {
    m_parser.addPositionalArgument(name, description);
    ++m_positionals;
}

void Arguments::positionals(const QString& name, const QString& description) {
    m_parser.addPositionalArgument(name, description, name + "...");
    m_many = true;
}

bool Arguments::parse(const QStringList& args) {
    if (!m_parser.parse(QStringList{m_command} + args))
        throw core::Error::usage(m_parser.errorText().toStdString());
    if (m_parser.isSet("help")) {
        std::fputs(qPrintable(m_parser.helpText()), stdout);
        return false;
    }
    const qsizetype given = m_parser.positionalArguments().size();
    if (m_many && given == 0)
        throw core::Error::usage(core::cat(m_command.toStdString(), " takes one or more file arguments"));
    if (!m_many && given != m_positionals)
        throw core::Error::usage(core::cat(m_command.toStdString(), " takes exactly ",
                                           m_positionals, " file argument(s), ", given,
                                           " given"));
    return true;
}

QString Arguments::required(const QString& name, const QString& spelling) const {
    if (!m_parser.isSet(name))
        throw core::Error::usage(spelling.toStdString() + " is required", flag(name));
    return m_parser.value(name);
}

int Arguments::integer(const QString& name, int lo, int hi) const {
    bool ok = false;
    const int v = m_parser.value(name).toInt(&ok);
    if (!ok || v < lo || v > hi)
        throw core::Error::usage(core::cat(flag(name), " takes a whole number in ", lo, "..", hi),
                                 flag(name));
    return v;
}

double Arguments::number(const QString& name, double lo, double hi) const {
    bool ok = false;
    const double v = m_parser.value(name).toDouble(&ok);
    if (!ok || !(v >= lo && v <= hi))
        throw core::Error::usage(core::cat(flag(name), " takes a number in ", lo, "..", hi),
                                 flag(name));
    return v;
}

std::pair<int, int> Arguments::size(const QString& name, int limit) const {
    const QStringList parts = m_parser.value(name).split('x');
    bool okW = false, okH = false;
    const int w = parts.size() == 2 ? parts[0].toInt(&okW) : 0;
    const int h = parts.size() == 2 ? parts[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 1 || h < 1 || w > limit || h > limit)
        throw core::Error::usage(core::cat(flag(name), " takes WxH, each 1..", limit),
                                 flag(name));
    return {w, h};
}

core::EvaluatorKind Arguments::evaluator() const {
    const auto kind = core::evaluatorFromString(m_parser.value("evaluator").toStdString());
    if (!kind)
        throw core::Error::usage("--evaluator must be deboor or basis", "--evaluator");
    return *kind;
}

render::Method Arguments::method() const {
    const auto method = render::methodFromString(m_parser.value("method").toStdString());
    if (!method)
        throw core::Error::usage("--method must be direct, tessellated or reference", "--method");
    return *method;
}

QString Arguments::withDefault(const QString& text, const QString& value) {
    return QStringLiteral("%1 (default %2).").arg(text, value);
}

QCommandLineOption evaluatorOption() {
    const QString fallback = QString::fromUtf8(core::toString(render::GeometrySettings{}.evaluator));
    return {"evaluator", Arguments::withDefault("deboor or basis", fallback), "E", fallback};
}

} // namespace cli
