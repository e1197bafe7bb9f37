#pragma once
// Whether points seen along a ray (their coordinates (x, y) in the ray's two planes) leave the
// ray out of their convex hull. Shared by the direct method's culling and its subdivision
// fallback; the reference intersector keeps its own, simpler test.
#include <cmath>

namespace render {

// The points are swept by angle about the ray; they miss it when they fit in a wedge narrower
// than a half turn. A point within its `near` bound of the ray (|x| + |y| <= near), or a wedge
// within 1e-9 of a half turn, counts as a possible hit: rounding cannot cull a root.
// point(k, x, y, near) fills point k.
template <class Point>
bool hullMissesRay(int count, Point&& point) {
    constexpr double kMargin = 1e-9;
    double loX = 0, loY = 0, hiX = 0, hiY = 0;
    for (int k = 0; k < count; ++k) {
        double x, y, near;
        point(k, x, y, near);
        const double length = std::abs(x) + std::abs(y);
        if (!(length > near))
            return false;
        if (k == 0) {
            loX = hiX = x;
            loY = hiY = y;
            continue;
        }
        const double fromLo = loX * y - loY * x, toHi = x * hiY - y * hiX;
        const double scale = kMargin * length *
                             (std::abs(loX) + std::abs(loY) + std::abs(hiX) + std::abs(hiY));
        if (fromLo >= -scale && toHi >= -scale && loX * x + loY * y + x * hiX + y * hiY > -scale)
            continue; // inside the wedge
        if (fromLo > scale && toHi < 0) { // counter-clockwise past hi, within a half turn of lo
            hiX = x;
            hiY = y;
        } else if (toHi > scale && fromLo < 0) { // clockwise past lo, within a half turn of hi
            loX = x;
            loY = y;
        } else {
            return false; // the points surround the ray (or come too near a half turn)
        }
    }
    return count > 0;
}

} // namespace render
