#include "S3dLexer.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace core {

namespace {

// A name comment, written by Patchwork before a block: "#@name Left wing".
constexpr std::string_view kNameComment = "#@name ";
// The scene's picture size: "#@render-size 1920 1080".
constexpr std::string_view kRenderSizeComment = "#@render-size ";
constexpr int kMaxRenderSide = 16384; // render::kMaxImageSide, which the model cannot see
// How far a patch's trims may lie from the true edges: "#@edge-tolerance 0.0019".
constexpr std::string_view kEdgeToleranceComment = "#@edge-tolerance ";

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

} // namespace

void S3dLexer::readRenderSize(std::string_view fields) {
    int size[2] = {0, 0};
    const char* at = fields.data();
    const char* end = fields.data() + fields.size();
    for (int k = 0; k < 2; ++k) {
        while (at < end && isSpace(*at))
            ++at;
        const auto [next, error] = std::from_chars(at, end, size[k]);
        if (error != std::errc() || size[k] < 1 || size[k] > kMaxRenderSide)
            fail(m_lineNo, cat("render size '", fields, "' is not two whole numbers 1 .. ", kMaxRenderSide),
                 "render size");
        at = next;
    }
    while (at < end && isSpace(*at))
        ++at;
    if (at != end)
        fail(m_lineNo, cat("render size '", fields, "' has more than two numbers"), "render size");
    if (m_renderSize)
        fail(m_lineNo, "a second render size: a scene has one", "render size");
    m_renderSize = std::pair{size[0], size[1]};
}

bool S3dLexer::next(Line& line) {
    while (m_pos < m_text.size()) {
        const size_t end = std::min(m_text.find('\n', m_pos), m_text.size());
        std::string_view raw = m_text.substr(m_pos, end - m_pos);
        m_pos = end + 1;
        ++m_lineNo;
        if (raw.size() > kMaxLineLength)
            fail(m_lineNo,
                 cat("line is ", raw.size(), " characters long, the limit is ", kMaxLineLength));
        for (size_t i = 0; i < raw.size(); ++i) {
            const auto c = static_cast<unsigned char>(raw[i]);
            if (c < 0x20 && !isSpace(raw[i]))
                fail(m_lineNo, cat("this is not a text file (control byte 0x", std::hex,
                                   static_cast<int>(c), std::dec, " at column ", i + 1, ")"));
        }
        size_t start = 0;
        while (start < raw.size() && isSpace(raw[start]))
            ++start;
        if (raw.substr(start).starts_with(kNameComment)) {
            m_pendingName = normalizedName(raw.substr(start + kNameComment.size()));
            continue;
        }
        if (raw.substr(start).starts_with(kRenderSizeComment)) {
            readRenderSize(raw.substr(start + kRenderSizeComment.size()));
            continue;
        }
        if (raw.substr(start).starts_with(kEdgeToleranceComment)) {
            std::string_view value = raw.substr(start + kEdgeToleranceComment.size());
            while (!value.empty() && isSpace(value.back()))
                value.remove_suffix(1);
            double tolerance = 0;
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), tolerance);
            if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(tolerance) ||
                tolerance < 0)
                fail(m_lineNo, cat("edge tolerance '", value, "' is not a number >= 0"), "edge tolerance");
            m_pendingEdgeTolerance = tolerance;
            continue;
        }
        if (const size_t hash = raw.find('#'); hash != std::string_view::npos)
            raw = raw.substr(0, hash);
        line.number = m_lineNo;
        line.tokens.clear();
        size_t i = 0;
        while (i < raw.size()) {
            while (i < raw.size() && isSpace(raw[i]))
                ++i;
            const size_t b = i;
            while (i < raw.size() && !isSpace(raw[i]))
                ++i;
            if (i > b)
                line.tokens.push_back(raw.substr(b, i - b));
        }
        if (!line.tokens.empty())
            return true;
    }
    return false;
}

double S3dLexer::number(const Line& l, size_t field) const {
    std::string_view t = l.tokens[field];
    std::string_view digits = t;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-')
        digits.remove_prefix(1); // from_chars has no '+'
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
        fail(l.number, cat("field ", field, " of '", l.tokens[0], "' (", t, ") is out of range"),
             cat(l.tokens[0], " field ", field));
    if (ec != std::errc() || end != digits.data() + digits.size())
        fail(l.number, cat("field ", field, " of '", l.tokens[0], "' (", t, ") is not a number"),
             cat(l.tokens[0], " field ", field));
    if (!std::isfinite(value))
        fail(l.number, cat("field ", field, " of '", l.tokens[0], "' (", t, ") is not finite"),
             cat(l.tokens[0], " field ", field));
    return value;
}

int S3dLexer::wholeNumber(const Line& l, size_t field) const {
    const double v = number(l, field);
    if (v != std::floor(v) || std::abs(v) > 2e9)
        fail(l.number, cat("field ", field, " of '", l.tokens[0], "' (", l.tokens[field],
                           ") must be a whole number"));
    return static_cast<int>(v);
}

void S3dLexer::requireFields(const Line& l, size_t count) const {
    if (l.tokens.size() - 1 != count)
        fail(l.number,
             cat("'", l.tokens[0], "' has ", l.tokens.size() - 1, " field(s), expected ", count));
}

void S3dLexer::requireAtLeast(const Line& l, size_t count) const {
    if (l.tokens.size() - 1 < count)
        fail(l.number, cat("'", l.tokens[0], "' has ", l.tokens.size() - 1,
                           " field(s), expected at least ", count));
}

glm::dvec3 S3dLexer::vec3(const Line& l, size_t first) const {
    return {number(l, first), number(l, first + 1), number(l, first + 2)};
}

glm::dvec3 S3dLexer::colour(const Line& l) const {
    requireFields(l, 3);
    const glm::dvec3 c = vec3(l, 1);
    for (int i = 0; i < 3; ++i)
        if (c[i] < 0 || c[i] > 1)
            fail(l.number, cat("colour component ", i + 1, " of '", l.tokens[0], "' is ", c[i],
                               ", expected 0..1"));
    return c;
}

S3dLine S3dLexer::blockLine(const Line& open) {
    Line l;
    if (!next(l))
        fail(open.number, cat("end of file inside the '", open.tokens[0],
                              "' block opened here: missing 'E 0 0 0'"));
    return l;
}

void S3dLexer::unexpected(const Line& l, const Line& open) const {
    const std::string_view c = l.tokens[0];
    static const std::string_view blocks[] = {"P", "L", "M", "T", "C", "B"};
    for (auto b : blocks)
        if (c == b)
            fail(l.number, cat("'", c, "' inside the '", open.tokens[0], "' block opened at line ",
                               open.number, ": missing 'E 0 0 0'"));
    fail(l.number, cat("unexpected command '", c, "' inside the '", open.tokens[0],
                       "' block opened at line ", open.number));
}

} // namespace core
