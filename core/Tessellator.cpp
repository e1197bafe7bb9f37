#include "Tessellator.h"

namespace core {

std::vector<double> uniformParameters(const BSplineSurface& s, ParamDir dir, int steps) {
    const auto& k = s.knots(dir);
    const int p = s.degree(dir), n = s.count(dir);
    std::vector<double> params;
    for (int i = p; i < n; ++i) {
        if (!(k[i] < k[i + 1]))
            continue;
        for (int step = 0; step < steps; ++step)
            params.push_back(k[i] + (k[i + 1] - k[i]) * step / steps);
    }
    params.push_back(k[n]);
    return params;
}

TriangleMesh tessellateUniform(const BSplineSurface& s, int stepsPerSpan, EvaluatorKind kind) {
    const std::vector<double> us = uniformParameters(s, ParamDir::U, std::max(1, stepsPerSpan));
    const std::vector<double> vs = uniformParameters(s, ParamDir::V, std::max(1, stepsPerSpan));
    TriangleMesh mesh;
    const size_t cols = us.size(), rows = vs.size();
    mesh.positions.reserve(cols * rows);
    mesh.normals.reserve(cols * rows);
    mesh.uvs.reserve(cols * rows);
    for (double v : vs)
        for (double u : us) {
            const SurfacePoint sp = evaluate(kind, s, u, v);
            mesh.positions.push_back(sp.position);
            mesh.normals.push_back(unitNormal(kind, s, u, v, sp));
            mesh.uvs.push_back({u, v});
        }
    mesh.indices.reserve((cols - 1) * (rows - 1) * 6);
    for (size_t j = 0; j + 1 < rows; ++j)
        for (size_t i = 0; i + 1 < cols; ++i) {
            const auto a = static_cast<uint32_t>(i + j * cols);
            const auto b = a + 1, c = a + static_cast<uint32_t>(cols), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

} // namespace core
