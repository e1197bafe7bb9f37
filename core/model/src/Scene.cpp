#include "patchwork/core/Scene.h"

#include "patchwork/core/Text.h"

namespace core {

std::vector<uint32_t> Mesh::triangleIndices() const {
    std::vector<uint32_t> triangles;
    size_t at = 0;
    for (uint32_t size : faceSizes) {
        for (uint32_t k = 1; k + 1 < size; ++k)
            triangles.insert(triangles.end(),
                             {faceIndices[at], faceIndices[at + k], faceIndices[at + k + 1]});
        at += size;
    }
    return triangles;
}

Bounds Mesh::bounds() const {
    Bounds b;
    for (const auto& p : positions)
        b.add(p);
    return b;
}

ObjectId Scene::addPatch(BSplineSurface surface, Material material, std::string name) {
    const ObjectId id = m_nextId++;
    if (name.empty())
        name = cat("Patch ", patches.size() + 1);
    patches.push_back({id, std::move(name), std::move(surface), material, {}});
    return id;
}

ObjectId Scene::addMesh(Mesh mesh, Material material, std::string name) {
    const ObjectId id = m_nextId++;
    if (name.empty())
        name = cat(mesh.kind == Mesh::Kind::Polyline ? "Polyline " : "Mesh ", meshes.size() + 1);
    meshes.push_back({id, std::move(name), std::move(mesh), material});
    return id;
}

ObjectId Scene::addCurve(NurbsCurve curve, std::string name) {
    const ObjectId id = m_nextId++;
    if (name.empty())
        name = cat("Curve ", curves.size() + 1);
    curves.push_back({id, std::move(name), std::move(curve)});
    return id;
}

PatchObject* Scene::findPatch(ObjectId id) {
    for (auto& p : patches)
        if (p.id == id)
            return &p;
    return nullptr;
}

const PatchObject* Scene::findPatch(ObjectId id) const {
    return const_cast<Scene*>(this)->findPatch(id);
}

int Scene::patchIndex(ObjectId id) const {
    for (size_t i = 0; i < patches.size(); ++i)
        if (patches[i].id == id)
            return static_cast<int>(i);
    return -1;
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const auto& p : patches)
        for (const auto& q : p.surface.points())
            b.add(q);
    for (const auto& m : meshes)
        b.add(m.mesh.bounds());
    for (const auto& c : curves)
        for (const auto& q : c.curve.points())
            b.add(q);
    return b;
}

Camera Scene::effectiveCamera(double aspect) const {
    return camera ? *camera : frameBounds(bounds(), 40.0, aspect);
}

} // namespace core
