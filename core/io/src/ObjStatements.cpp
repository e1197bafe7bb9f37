#include "ObjStatements.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace io {

std::vector<Statement> statementsOf(const std::string& text) {
    std::vector<Statement> out;
    std::istringstream in(text);
    std::string raw;
    int lineNo = 0;
    bool continued = false;
    while (std::getline(in, raw)) {
        ++lineNo;
        if (const size_t hash = raw.find('#'); hash != std::string::npos)
            raw.resize(hash);
        while (!raw.empty() && (raw.back() == '\r' || raw.back() == ' ' || raw.back() == '\t'))
            raw.pop_back();
        const bool continues = !raw.empty() && raw.back() == '\\';
        if (continues)
            raw.pop_back();
        std::istringstream words(raw);
        if (!continued)
            out.push_back({lineNo, {}});
        for (std::string w; words >> w;)
            out.back().words.push_back(w);
        if (!continued && out.back().words.empty())
            out.pop_back();
        continued = continues && !out.empty();
    }
    return out;
}

double objNumber(const Statement& s, size_t i, const std::string& file) {
    if (i >= s.words.size())
        throw core::Error::badInput(core::cat("'", s.words[0], "' needs more numbers"), file, s.line);
    const std::string& w = s.words[i];
    double value = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(value))
        throw core::Error::badInput(core::cat("'", w, "' is not a finite number (", s.words[0], ")"),
                                    file, s.line);
    return value;
}

size_t objIndex(const Statement& s, const std::string& word, size_t count, const char* what,
                const std::string& file) {
    const std::string first = word.substr(0, word.find('/'));
    long value = 0;
    const auto [end, ec] = std::from_chars(first.data(), first.data() + first.size(), value);
    if (ec != std::errc() || end != first.data() + first.size() || value == 0)
        throw core::Error::badInput(core::cat("'", word, "' is not a ", what, " index"), file, s.line);
    const long resolved = value > 0 ? value - 1 : long(count) + value;
    if (resolved < 0 || resolved >= long(count))
        throw core::Error::badInput(
            core::cat(what, " index ", value, " does not exist (", count, " ", what, "(s) so far)"),
            file, s.line);
    return size_t(resolved);
}

} // namespace io
