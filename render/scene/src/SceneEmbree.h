#pragma once
// The Embree scene behind a RenderScene: the device, the scene and the record behind each
// geometry id. Shared by the build (RenderScene.cpp) and the queries (SceneQueries.cpp).
#include "EmbreeCallbacks.h"

#include "patchwork/render/RenderScene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace render {

using detail::GeometryRecord;

struct RenderScene::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<std::unique_ptr<GeometryRecord>> records; // indexed by geometry id
    std::vector<std::vector<uint32_t>> meshIndices;       // triangulated s3d meshes
    ~Embree() {
        if (scene)
            rtcReleaseScene(scene);
        if (device)
            rtcReleaseDevice(device);
    }

    unsigned attach(RTCGeometry geometry, std::unique_ptr<GeometryRecord> record) {
        rtcSetGeometryUserData(geometry, record.get());
        rtcCommitGeometry(geometry);
        const unsigned id = rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
        if (records.size() <= id)
            records.resize(id + 1);
        records[id] = std::move(record);
        return id;
    }

    void addTriangles(const std::vector<glm::dvec3>& positions, std::vector<uint32_t> indices,
                      std::unique_ptr<GeometryRecord> record) {
        if (indices.empty())
            return;
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              positions.size()));
        for (size_t i = 0; i < positions.size(); ++i)
            for (int c = 0; c < 3; ++c)
                v[3 * i + c] = static_cast<float>(positions[i][c]);
        auto* idx = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), indices.size() / 3));
        std::copy(indices.begin(), indices.end(), idx);
        record->indices = std::move(indices);
        record->positions = positions;
        attach(geom, std::move(record));
    }
};

} // namespace render
