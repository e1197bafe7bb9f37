#pragma once
// Everything an s3d file holds: patches (with stable ids), plain geometry, camera and lights.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/NurbsCurve.h"
#include "patchwork/core/Trim.h"
#include "patchwork/core/Bounds.h"
#include "patchwork/core/Camera.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace core {

struct Material {
    glm::dvec3 diffuse{0.8, 0.8, 0.8};
    glm::dvec3 specular{0.2, 0.2, 0.2};
    double phongExponent = 32.0;
    double reflectance = 0.0;
    bool operator==(const Material&) const = default;
};

// Plain geometry from s3d P (polygons), M (indexed triangles) and L (polyline) blocks.
struct Mesh {
    enum class Kind { Polygons, Triangles, Polyline };
    Kind kind = Kind::Triangles;
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;   // empty, or one per position
    std::vector<uint32_t> faceSizes;   // vertices per face (Polygons, Triangles: all 3)
    std::vector<uint32_t> faceIndices; // concatenated faces
    bool operator==(const Mesh&) const = default;
    Bounds bounds() const;
    // Three indices a triangle: each face as a fan (s3d polygons are convex).
    std::vector<uint32_t> triangleIndices() const;
};

struct PointLight {
    glm::dvec3 position{0.0};
    glm::dvec3 color{1.0};
    bool operator==(const PointLight&) const = default;
};

using ObjectId = uint64_t;

// Ids are session-local handles for undo and selection; equality compares content only.
struct PatchObject {
    ObjectId id = 0;
    std::string name;
    BSplineSurface surface;
    Material material;
    std::vector<TrimLoop> trims; // in the surface's (u, v); none: the whole domain
    // How far the trims may lie from the true edges (world units): a CAD file's edge tolerance
    // (s3d `#@edge-tolerance`); 0 for trims made here, which are exact. Hits that near a trim
    // count as inside, so faces that share an edge leave no gap between them.
    double edgeTolerance = 0;
    bool operator==(const PatchObject& o) const {
        return name == o.name && surface == o.surface && material == o.material &&
               trims == o.trims && edgeTolerance == o.edgeTolerance;
    }
};

struct MeshObject {
    ObjectId id = 0;
    std::string name;
    Mesh mesh;
    Material material;
    bool operator==(const MeshObject& o) const {
        return name == o.name && mesh == o.mesh && material == o.material;
    }
};

// A curve in space (s3d `N` block): input of the surface tools, not ray-traced.
struct CurveObject {
    ObjectId id = 0;
    std::string name;
    NurbsCurve curve;
    bool operator==(const CurveObject& o) const { return name == o.name && curve == o.curve; }
};

// The picture's size in pixels, when the scene asks for one (s3d `#@render-size`): the camera's
// vertical field of view covers its height, the aspect widens or narrows the framing.
struct ImageSize {
    int width = 0, height = 0;
    bool operator==(const ImageSize&) const = default;
};

class Scene {
public:
    std::vector<PatchObject> patches; // in file order: index i is the i-th T block
    std::vector<MeshObject> meshes;
    std::vector<CurveObject> curves; // in file order
    std::optional<Camera> camera;
    std::vector<PointLight> lights;
    std::optional<glm::dvec3> ambient;
    std::optional<ImageSize> renderSize; // none: the window's or the command's own size

    // Content equality: ids and the id counter are not content.
    bool operator==(const Scene& o) const {
        return patches == o.patches && meshes == o.meshes && curves == o.curves && camera == o.camera &&
               lights == o.lights && ambient == o.ambient && renderSize == o.renderSize;
    }

    ObjectId addPatch(BSplineSurface surface, Material material, std::string name = {});
    ObjectId addMesh(Mesh mesh, Material material, std::string name = {});
    ObjectId addCurve(NurbsCurve curve, std::string name = {});

    PatchObject* findPatch(ObjectId id);
    const PatchObject* findPatch(ObjectId id) const;
    int patchIndex(ObjectId id) const; // -1 when absent

    // Control-net bounds of patches and curves (they contain the surfaces and curves) and mesh
    // vertices.
    Bounds bounds() const;

    // The camera the file gives, or one framing the scene.
    Camera effectiveCamera(double aspect) const;

private:
    ObjectId m_nextId = 1;
};

} // namespace core
