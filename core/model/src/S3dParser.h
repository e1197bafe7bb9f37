#pragma once
// The s3d reader's parser (internal to core): one member per command or block. The scene-level
// commands, materials, camera and meshes are in S3dReader.cpp; the free-form blocks (patches,
// their trim loops, curves) in S3dFreeformBlocks.cpp.
#include "S3dLexer.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"

#include <string>
#include <string_view>

namespace core::detail {

class S3dParser : S3dLexer {
public:
    S3dParser(std::string_view text, std::string file) : S3dLexer(text, std::move(file)) {}

    S3dReadResult parse();

private:
    void warn(int line, const std::string& message) {
        m_result.warnings.push_back(cat(file(), ":", line, ": ", message));
    }

    // --- commands and blocks
    void material(const Line& l);
    void camera(const Line& open);
    void polygon(const Line& open);
    void polyline(const Line& open);
    void curve(const Line& open);
    void triangleMesh(const Line& open);
    void patch(const Line& open);
    TrimLoop trimLoop(const Line& header, const Line& open);
    TrimCurve trimCurve(const Line& header, const Line& open);
    void skipBlock(const Line& open);

    bool m_polygonOpen = false; // the previous block was a P that can take more polygons
    Material m_material;
    S3dReadResult m_result;
};

} // namespace core::detail
