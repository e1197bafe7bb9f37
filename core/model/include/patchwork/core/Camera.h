#pragma once
// The pinhole camera of docs/s3d.md, shared by the viewport, the ray tracer and every tool.
#include "patchwork/core/Error.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace core {

struct Bounds;

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction; // unit length
};

struct Camera {
    glm::dvec3 eye{0.0, -5.0, 0.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 0.0, 1.0};
    double fovyDegrees = 40.0;
    // > 0: an orthographic camera (s3d `C 0 1 h`) whose view is this many units high; rays are
    // parallel to forward, from the image plane through the eye. fovy is then unused.
    double orthographicHeight = 0.0;

    bool operator==(const Camera&) const = default;
    bool orthographic() const { return orthographicHeight > 0; }
    // The height in world units the view shows at `distance` along forward (the same at every
    // distance when orthographic): 2 distance tan(fovy / 2), or orthographicHeight.
    double viewHeightAt(double distance) const;
    // World units one pixel spans at distance `distance` (the same at every distance when
    // orthographic): for panning and picking tolerances.
    double worldPerPixel(double distance, int viewHeight) const;

    // Orthonormal frame: forward f, right r = f x up, true up u = r x f.
    glm::dvec3 forward() const;
    glm::dvec3 right() const;
    glm::dvec3 trueUp() const;

    // The primary ray through continuous image position (x, y): x to the right, y down from the
    // top, pixel centres at +0.5, image width x height pixels.
    Ray ray(double x, double y, int width, int height) const;

    // The matching OpenGL matrices (right-handed view; perspective with this fovy, or the
    // orthographic box of this height).
    glm::dmat4 viewMatrix() const;
    glm::dmat4 projectionMatrix(double aspect, double zNear, double zFar) const;

    // Why this camera cannot be used, or nullopt: fovy outside (0, 180), eye == target, up
    // parallel to the view direction, non-finite values.
    std::optional<Error> problem() const;
};

// A camera looking at the whole box from the front-right, above, with vertical fovy, so the
// box's bounding sphere fits the view at the given aspect ratio.
// Primary rays of one image, the camera's frame worked out once (Camera::ray per pixel redoes
// it): the same arithmetic, so the same rays to the last bit.
class CameraRays {
public:
    CameraRays(const Camera& camera, int width, int height);
    Ray ray(double x, double y) const;

private:
    glm::dvec3 m_eye, m_forward, m_right, m_up;
    double m_width, m_height, m_aspect, m_h;
    bool m_orthographic;
};

Camera frameBounds(const Bounds& bounds, double fovyDegrees, double aspect);

// Frame `frame` of a `frames`-frame turntable: the eye turned about the up axis through the
// target by 360 frame / frames degrees (counter-clockwise seen from above), up and lens kept.
// Quarter turns are exact.
Camera turntable(const Camera& camera, int frame, int frames);

} // namespace core
