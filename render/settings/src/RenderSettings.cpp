#include "patchwork/render/RenderSettings.h"

namespace render {

std::string_view toString(Method method) {
    switch (method) {
    case Method::Direct:
        return "direct";
    case Method::Tessellated:
        return "tessellated";
    case Method::Reference:
        return "reference";
    }
    return "direct";
}

std::optional<Method> methodFromString(std::string_view text) {
    if (text == "direct")
        return Method::Direct;
    if (text == "tessellated")
        return Method::Tessellated;
    if (text == "reference")
        return Method::Reference;
    return std::nullopt;
}

} // namespace render

#include <glm/geometric.hpp>

#include <algorithm>

namespace render {

double sceneSize(const core::Scene& scene) {
    const core::Bounds bounds = scene.bounds();
    return bounds.empty() ? 1.0 : std::max(glm::length(bounds.extent()), 1e-9);
}

} // namespace render
