#pragma once
// An OBJ file as statements (comments and '\' continuations resolved, each with the line it
// starts on), and reading their numbers and indices with messages that name file and line.
#include <string>
#include <vector>

namespace io {

struct Statement {
    int line = 0; // where it starts
    std::vector<std::string> words;
};

std::vector<Statement> statementsOf(const std::string& text);

// Word i of s as a finite number; throws core::Error naming `file` and the line otherwise.
double objNumber(const Statement& s, size_t i, const std::string& file);
// An index as OBJ writes them: 1-based, or negative counting back from the latest of `count`;
// "7/2/3": the first number. Throws core::Error when it names nothing that exists.
size_t objIndex(const Statement& s, const std::string& word, size_t count, const char* what,
                const std::string& file);

} // namespace io
