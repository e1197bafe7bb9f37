#include "patchwork/core/Camera.h"

#include "patchwork/core/Bounds.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace core {

glm::dvec3 Camera::forward() const {
    return glm::normalize(target - eye);
}
glm::dvec3 Camera::right() const {
    return glm::normalize(glm::cross(forward(), up));
}
glm::dvec3 Camera::trueUp() const {
    return glm::cross(right(), forward());
}

Ray Camera::ray(double x, double y, int width, int height) const {
    return CameraRays(*this, width, height).ray(x, y);
}

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : m_eye(camera.eye), m_forward(camera.forward()),
      m_right(glm::normalize(glm::cross(m_forward, camera.up))),
      m_up(glm::cross(m_right, m_forward)), m_width(width), m_height(height),
      m_aspect(static_cast<double>(width) / height),
      m_h(camera.orthographic() ? 0.5 * camera.orthographicHeight
                                : std::tan(glm::radians(camera.fovyDegrees) * 0.5)),
      m_orthographic(camera.orthographic()) {}

Ray CameraRays::ray(double x, double y) const {
    const double sx = (2.0 * x / m_width - 1.0) * m_aspect * m_h;
    const double sy = (1.0 - 2.0 * y / m_height) * m_h;
    if (m_orthographic) // s3d.md: origin E + sx r + sy u, direction f
        return {m_eye + sx * m_right + sy * m_up, m_forward};
    return {m_eye, glm::normalize(m_forward + sx * m_right + sy * m_up)};
}

double Camera::viewHeightAt(double distance) const {
    return orthographic() ? orthographicHeight
                          : 2.0 * distance * std::tan(glm::radians(fovyDegrees) * 0.5);
}

double Camera::worldPerPixel(double distance, int viewHeight) const {
    return viewHeightAt(distance) / std::max(1, viewHeight);
}

glm::dmat4 Camera::viewMatrix() const {
    return glm::lookAt(eye, target, up);
}

glm::dmat4 Camera::projectionMatrix(double aspect, double zNear, double zFar) const {
    if (orthographic()) {
        const double h = 0.5 * orthographicHeight, w = h * aspect;
        return glm::ortho(-w, w, -h, h, zNear, zFar);
    }
    return glm::perspective(glm::radians(fovyDegrees), aspect, zNear, zFar);
}

std::optional<Error> Camera::problem() const {
    auto finite = [](const glm::dvec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    if (!finite(eye) || !finite(target) || !finite(up) || !std::isfinite(fovyDegrees) ||
        !std::isfinite(orthographicHeight))
        return Error::badInput("camera values must be finite");
    if (orthographicHeight < 0)
        return Error::badInput("an orthographic view's height must be > 0", {}, 0, "height");
    if (!orthographic() && !(fovyDegrees > 0 && fovyDegrees < 180))
        return Error::badInput("field of view must lie strictly between 0 and 180 degrees", {}, 0,
                              "fovy");
    const glm::dvec3 d = target - eye;
    if (glm::length(d) == 0)
        return Error::badInput("camera eye and target coincide", {}, 0, "eye");
    if (glm::length(up) == 0 ||
        glm::length(glm::cross(glm::normalize(d), glm::normalize(up))) < 1e-9)
        return Error::badInput("camera up vector is zero or parallel to the view direction", {}, 0,
                              "up");
    return std::nullopt;
}

Camera frameBounds(const Bounds& bounds, double fovyDegrees, double aspect) {
    Camera c;
    c.fovyDegrees = fovyDegrees;
    c.up = {0.0, 0.0, 1.0};
    if (bounds.empty()) {
        c.eye = {0.0, -5.0, 2.0};
        c.target = {0.0, 0.0, 0.0};
        return c;
    }
    const double radius = std::max(0.5 * glm::length(bounds.extent()), 1e-6);
    const double halfFovy = glm::radians(fovyDegrees) * 0.5;
    const double halfFovx = std::atan(std::tan(halfFovy) * aspect);
    const double distance = radius / std::sin(std::min(halfFovy, halfFovx));
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.45, -1.0, 0.65));
    c.target = bounds.center();
    c.eye = c.target + direction * distance;
    return c;
}

Camera turntable(const Camera& camera, int frame, int frames) {
    if (frames <= 0)
        return camera;
    frame %= frames;
    // Exact sine and cosine where the turn is a multiple of 90 degrees.
    double c, s;
    if ((4 * frame) % frames == 0) {
        static constexpr double kCos[] = {1, 0, -1, 0}, kSin[] = {0, 1, 0, -1};
        c = kCos[4 * frame / frames];
        s = kSin[4 * frame / frames];
    } else {
        const double angle = 2.0 * 3.14159265358979323846 * frame / frames;
        c = std::cos(angle);
        s = std::sin(angle);
    }
    const glm::dvec3 k = glm::normalize(camera.up), d = camera.eye - camera.target;
    // Rodrigues: d cos + (k x d) sin + k (k . d)(1 - cos).
    Camera turned = camera;
    turned.eye = camera.target + d * c + glm::cross(k, d) * s + k * glm::dot(k, d) * (1.0 - c);
    return turned;
}

} // namespace core
