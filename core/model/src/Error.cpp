#include "patchwork/core/Error.h"

namespace core {

Error::Error(ErrorKind kind, std::string message, std::string file, int line, std::string field)
    : m_kind(kind), m_message(std::move(message)), m_file(std::move(file)), m_line(line),
      m_field(std::move(field)) {
    if (!m_file.empty()) {
        m_what = m_file;
        if (m_line > 0)
            m_what.append(":").append(std::to_string(m_line));
        m_what.append(": ");
    }
    m_what.append(m_message);
}

Error Error::at(std::string file, int line) const {
    return Error(m_kind, m_message, std::move(file), line, m_field);
}

} // namespace core
