#pragma once
// The lexical layer of the s3d reader: lines split into fields (comments and name comments
// handled), numbers read exactly, field counts checked, every failure a core::Error naming the
// file, the line and the field.
#include "patchwork/core/Error.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

namespace core {

struct S3dLine {
    int number = 0;
    std::vector<std::string_view> tokens;
};

class S3dLexer {
public:
    S3dLexer(std::string_view text, std::string file) : m_text(text), m_file(std::move(file)) {}

protected:
    using Line = S3dLine;
    bool next(Line& line); // the next line with a command; false at end of file
    void readRenderSize(std::string_view fields);
    [[noreturn]] void fail(int line, const std::string& message,
                           const std::string& field = {}) const {
        throw Error::badInput(message, m_file, line, field);
    }
    double number(const Line& l, size_t field) const;
    int wholeNumber(const Line& l, size_t field) const;
    void requireFields(const Line& l, size_t count) const;  // exactly count fields
    void requireAtLeast(const Line& l, size_t count) const; // headers: unused fields ignored
    glm::dvec3 vec3(const Line& l, size_t first) const;
    glm::dvec3 colour(const Line& l) const; // three fields in 0..1
    Line blockLine(const Line& open); // next line inside a block; fails at end of file
    [[noreturn]] void unexpected(const Line& l, const Line& open) const;

    const std::string& file() const { return m_file; }
    size_t textSize() const { return m_text.size(); }
    // The name of the last "#@name" comment, until a block takes it; likewise the last
    // "#@edge-tolerance" (a patch's, written for trims read from CAD files).
    std::string m_pendingName;
    double m_pendingEdgeTolerance = 0;
    // "#@render-size W H": the scene's picture size, once a file.
    std::optional<std::pair<int, int>> m_renderSize;

private:
    std::string_view m_text;
    size_t m_pos = 0;
    int m_lineNo = 0;
    std::string m_file;
};

} // namespace core
