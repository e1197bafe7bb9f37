#pragma once
// A test per file, named after it: GoogleTest takes letters, digits and '_' only.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

namespace test_support {

inline std::string fileTestName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

} // namespace test_support
