#include "patchwork/ui/views/DragController.h"

#include "patchwork/ui/views/Gizmo.h"

#include <glm/geometric.hpp>

#include <atomic>
#include <cmath>

namespace ui {

namespace {
constexpr double kParallel = 1e-9; // |cos| below which a ray misses the drag plane
}

int newDragId() {
    static std::atomic<int> last{0};
    return ++last;
}

void DragController::begin(std::vector<editor::ControlPointRef> points,
                           std::vector<glm::dvec3> start, const glm::dvec3& anchor,
                           const core::Ray& pressRay) {
    m_active = true;
    m_id = newDragId();
    m_points = std::move(points);
    m_start = std::move(start);
    m_anchor = anchor;
    m_pressRay = pressRay;
}

void DragController::end() {
    m_active = false;
}

std::optional<glm::dvec3> DragController::delta(const core::Camera& camera,
                                                const core::Ray& ray) const {
    const auto to = destination(camera, ray);
    return to ? std::optional(*to - m_anchor) : std::nullopt;
}

std::optional<glm::dvec3> DragController::destination(const core::Camera& camera,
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
    if (m_gridStep > 0) {
        const glm::dvec3 f = camera.forward();
        const glm::bvec3 moving = m_axis ? glm::bvec3(m_axis == 'x', m_axis == 'y', m_axis == 'z')
                                         : glm::bvec3(std::abs(f.x) < 0.999, std::abs(f.y) < 0.999,
                                                      std::abs(f.z) < 0.999);
        return snapToGrid(m_anchor + d, m_gridStep, moving);
    }
    return m_anchor + d;
}

std::vector<glm::dvec3> DragController::positionsWithAnchorAt(const glm::dvec3& destination) const {
    std::vector<glm::dvec3> after = positions(destination - m_anchor);
    for (size_t k = 0; k < m_start.size(); ++k)
        if (m_start[k] == m_anchor)
            after[k] = destination;
    return after;
}

std::vector<glm::dvec3> DragController::positions(const glm::dvec3& delta) const {
    std::vector<glm::dvec3> after;
    after.reserve(m_start.size());
    for (const auto& p : m_start)
        after.push_back(p + delta);
    return after;
}

} // namespace ui
