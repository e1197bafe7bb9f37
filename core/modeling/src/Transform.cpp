#include "patchwork/modeling/Transform.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace modeling {

glm::dmat4 translation(const glm::dvec3& offset) {
    return glm::translate(glm::dmat4(1.0), offset);
}

glm::dmat4 rotation(const glm::dvec3& axis, double degrees, const glm::dvec3& pivot) {
    // Quarter turns exactly: rotating by 90 degrees about z must send x to y, not to y + 6e-17 x.
    const double turns = degrees / 90.0;
    glm::dmat4 r;
    if (turns == std::round(turns) && glm::length(glm::cross(axis, glm::dvec3(1, 0, 0))) *
                                              glm::length(glm::cross(axis, glm::dvec3(0, 1, 0))) *
                                              glm::length(glm::cross(axis, glm::dvec3(0, 0, 1))) ==
                                          0) {
        const int q = ((int(std::round(turns)) % 4) + 4) % 4;
        const double c = q == 0 ? 1 : q == 2 ? -1 : 0, s = q == 1 ? 1 : q == 3 ? -1 : 0;
        const glm::dvec3 a = glm::normalize(axis);
        // Rodrigues with exact c and s; a is a signed unit axis, so every product is exact.
        r = glm::dmat4(1.0);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double cross = i == j ? 0 : (j == (i + 1) % 3 ? -a[(i + 2) % 3] : a[(i + 1) % 3]);
                r[j][i] = (i == j ? c : 0) + (1 - c) * a[i] * a[j] + s * cross;
            }
    } else {
        r = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
    }
    return translation(pivot) * r * translation(-pivot);
}

glm::dmat4 scaling(const glm::dvec3& factors, const glm::dvec3& pivot) {
    return translation(pivot) * glm::scale(glm::dmat4(1.0), factors) * translation(-pivot);
}

glm::dmat4 mirror(const glm::dvec3& normal, const glm::dvec3& pivot) {
    const glm::dvec3 n = glm::normalize(normal);
    glm::dmat4 m(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m[j][i] -= 2 * n[i] * n[j];
    return translation(pivot) * m * translation(-pivot);
}

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) {
    return glm::dvec3(m * glm::dvec4(p, 1.0));
}

core::BSplineSurface transformed(const core::BSplineSurface& surface, const glm::dmat4& m) {
    core::SurfaceData d = surface.data();
    for (glm::dvec3& p : d.points)
        p = apply(m, p);
    return core::BSplineSurface(std::move(d));
}

bool reversesOrientation(const glm::dmat4& m) {
    return glm::determinant(glm::dmat3(m)) < 0;
}

bool isUsable(const glm::dmat4& m) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m[i][j]))
                return false;
    return std::abs(glm::determinant(glm::dmat3(m))) > 1e-300;
}

} // namespace modeling
