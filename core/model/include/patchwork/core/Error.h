#pragma once
// Patchwork's one error type. Every library reports failure with it: thrown where a call
// cannot go on (a malformed file, an unwritable path), carried in a Result where failing is
// an ordinary outcome (a refused edit, a cancelled build). Front ends map it in one place:
// the CLI to exit codes and messages, the editor to the status bar or a dialog.
#include <cassert>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace core {

enum class ErrorKind {
    BadInput,  // the data is wrong: a file's contents, a value, an option
    Io,        // the system said no: unreadable, unwritable, disk full
    Refused,   // an edit the model cannot carry (the reason says why)
    Cancelled, // the user stopped it
    Usage,     // the request itself is wrong: an unknown option, a value out of its range
};

class Error : public std::exception {
public:
    // `file`, `line` (1-based, 0: none) and `field` locate the problem where that applies.
    Error(ErrorKind kind, std::string message, std::string file = {}, int line = 0,
          std::string field = {});

    static Error badInput(std::string message, std::string file = {}, int line = 0,
                          std::string field = {}) {
        return {ErrorKind::BadInput, std::move(message), std::move(file), line, std::move(field)};
    }
    static Error io(std::string message, std::string file = {}) {
        return {ErrorKind::Io, std::move(message), std::move(file)};
    }
    static Error refused(std::string message, std::string field = {}) {
        return {ErrorKind::Refused, std::move(message), {}, 0, std::move(field)};
    }
    static Error cancelled() { return {ErrorKind::Cancelled, "cancelled"}; }
    static Error usage(std::string message, std::string field = {}) {
        return {ErrorKind::Usage, std::move(message), {}, 0, std::move(field)};
    }

    ErrorKind kind() const { return m_kind; }
    const std::string& message() const { return m_message; } // a sentence for the user
    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& field() const { return m_field; } // e.g. "knots u", "--size"
    // "FILE:LINE: message", "FILE: message" or "message".
    const char* what() const noexcept override { return m_what.c_str(); }

    // The same error, located in a file (for callers that know where the data came from).
    Error at(std::string file, int line = 0) const;

private:
    ErrorKind m_kind;
    std::string m_message, m_file;
    int m_line;
    std::string m_field;
    std::string m_what;
};

// A value or the Error that prevented it.
template <class T> class [[nodiscard]] Result {
public:
    Result(T value) : m_state(std::move(value)) {}
    Result(Error error) : m_state(std::move(error)) {}

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() {
        assert(ok());
        return std::get<0>(m_state);
    }
    const T& value() const {
        assert(ok());
        return std::get<0>(m_state);
    }
    T& operator*() { return value(); }
    const T& operator*() const { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    const Error& error() const {
        assert(!ok());
        return std::get<1>(m_state);
    }

private:
    std::variant<T, Error> m_state;
};

// Done, or the Error that prevented it.
template <> class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : m_error(std::move(error)) {}
    bool ok() const { return !m_error; }
    explicit operator bool() const { return ok(); }
    const Error& error() const {
        assert(!ok());
        return *m_error;
    }

private:
    std::optional<Error> m_error;
};

using Status = Result<void>;

} // namespace core
