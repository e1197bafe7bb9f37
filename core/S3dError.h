#pragma once
#include <stdexcept>
#include <string>

namespace core {

// A problem with an s3d file; what() reads "FILE:LINE: message" ("FILE: message" when the
// problem is the file as a whole, line 0).
class S3dError : public std::runtime_error {
public:
    S3dError(std::string file, int line, std::string message)
        : std::runtime_error(format(file, line, message)), m_file(std::move(file)), m_line(line),
          m_message(std::move(message)) {}
    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& message() const { return m_message; }

private:
    static std::string format(const std::string& file, int line, const std::string& message) {
        std::string text = file;
        if (line > 0)
            text.append(":").append(std::to_string(line));
        return text.append(": ").append(message);
    }

    std::string m_file;
    int m_line;
    std::string m_message;
};

} // namespace core
