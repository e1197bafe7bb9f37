#include "Arcs.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace modeling::detail {

ArcNet arcNet(glm::dvec3 centre, glm::dvec3 x, glm::dvec3 y, double radius, double a0, double a1) {
    const double sweep = a1 - a0;
    const int pieces = std::max(1, int(std::ceil(sweep / (0.5 * glm::pi<double>()) - 1e-12)));
    const double step = sweep / pieces, middleWeight = std::cos(0.5 * step);
    auto at = [&](double angle, double r) {
        return centre + r * (std::cos(angle) * x + std::sin(angle) * y);
    };
    ArcNet net;
    net.points.push_back(at(a0, radius));
    net.weights.push_back(1.0);
    net.knots = {0, 0, 0};
    for (int i = 1; i <= pieces; ++i) {
        // The tangents at the piece's ends meet at radius / cos(half the piece).
        net.points.push_back(at(a0 + (i - 0.5) * step, radius / middleWeight));
        net.weights.push_back(middleWeight);
        net.points.push_back(at(a0 + i * step, radius));
        net.weights.push_back(1.0);
        const double k = i == pieces ? 1.0 : double(i) / pieces;
        net.knots.insert(net.knots.end(), i == pieces ? 3 : 2, k);
    }
    return net;
}

glm::dvec3 perpendicular(glm::dvec3 a) {
    const glm::dvec3 other = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(a, other));
}

} // namespace modeling::detail
