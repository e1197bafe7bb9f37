#include "patchwork/ui/DragController.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace ui {

namespace {
constexpr double kParallel = 1e-9; // |cos| below which a ray misses the drag plane
}

void DragController::begin(std::vector<editor::ControlPointRef> points,
                           std::vector<glm::dvec3> start, const glm::dvec3& anchor,
                           const core::Ray& pressRay) {
    m_active = true;
    m_points = std::move(points);
    m_start = std::move(start);
    m_anchor = anchor;
    m_pressRay = pressRay;
}

void DragController::end() {
    m_active = false;
    ++m_id;
}

std::optional<glm::dvec3> DragController::delta(const core::Camera& camera,
                                                const core::Ray& ray) const {
    const glm::dvec3 normal = camera.forward();
    const double denom = glm::dot(ray.direction, normal);
    const double denom0 = glm::dot(m_pressRay.direction, normal);
    if (std::abs(denom) < kParallel || std::abs(denom0) < kParallel)
        return std::nullopt;
    const glm::dvec3 now =
        ray.origin + ray.direction * (glm::dot(m_anchor - ray.origin, normal) / denom);
    const glm::dvec3 then = m_pressRay.origin + m_pressRay.direction *
                                                    (glm::dot(m_anchor - m_pressRay.origin, normal) /
                                                     denom0);
    glm::dvec3 d = now - then;
    if (m_axis) {
        const glm::dvec3 axis(m_axis == 'x', m_axis == 'y', m_axis == 'z');
        d = axis * glm::dot(d, axis);
    }
    return d;
}

std::vector<glm::dvec3> DragController::positions(const glm::dvec3& delta) const {
    std::vector<glm::dvec3> after;
    after.reserve(m_start.size());
    for (const auto& p : m_start)
        after.push_back(p + delta);
    return after;
}

} // namespace ui
