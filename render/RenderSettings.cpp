#include "RenderSettings.h"

namespace render {

std::string_view toString(Method method) {
    return method == Method::Direct ? "direct" : "tessellated";
}

std::optional<Method> methodFromString(std::string_view text) {
    if (text == "direct")
        return Method::Direct;
    if (text == "tessellated")
        return Method::Tessellated;
    return std::nullopt;
}

} // namespace render
