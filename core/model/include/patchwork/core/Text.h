#pragma once
// Message building without <format> (GCC 12 lacks it): cat("knot ", 3, " of ", 2.5).
// Doubles print as %g, which is what users read in messages; files use formatExact instead.
#include <sstream>
#include <string>

namespace core {

template <class... Parts> std::string cat(const Parts&... parts) {
    std::ostringstream out;
    (out << ... << parts);
    return out.str();
}

} // namespace core
