// pbrender-embree.so: the Embree side of occlusion/embree_plugin.h, dlopen'ed on first use.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "occlusion/embree_plugin.h"

namespace {

struct Scene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Scene() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

void attachMesh(const Scene& s, const pbr::OccluderMesh& mesh) {
    if (mesh.indices.size() < 3 || mesh.positions.empty()) return;
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // rtcSetNewGeometryBuffer pads and aligns as Embree needs (16 bytes readable past the end).
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) vertices[3 * i + std::size_t(c)] = mesh.positions[i][c];
    const std::size_t triangles = mesh.indices.size() / 3;
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangles));
    std::copy(mesh.indices.begin(), mesh.indices.begin() + std::ptrdiff_t(3 * triangles), indices);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);
}

void* buildScene(const pbr::OccluderMesh* meshes, std::size_t meshCount, std::string& error) {
    auto s = std::make_unique<Scene>();
    s->device = rtcNewDevice(nullptr);
    if (!s->device) {
        error = "cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")";
        return nullptr;
    }
    s->scene = rtcNewScene(s->device);
    rtcSetSceneFlags(s->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(s->scene, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t i = 0; i < meshCount; ++i) attachMesh(*s, meshes[i]);
    rtcCommitScene(s->scene);  // parallel BVH build
    // Checked here rather than thrown from Embree's error callback, which would unwind through C.
    if (const RTCError e = rtcGetDeviceError(s->device); e != RTC_ERROR_NONE) {
        error = "could not build the ambient-occlusion scene (error " + std::to_string(int(e)) + ")";
        return nullptr;
    }
    return s.release();
}

void releaseScene(void* scene) { delete static_cast<Scene*>(scene); }

int countUnoccluded(const void* scene, const glm::vec3& origin, const glm::vec3* directions, int count, float start,
                    float maxDistance) {
    const RTCScene rtc = static_cast<const Scene*>(scene)->scene;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    int open = 0;
    for (int i = 0; i < count; ++i) {
        RTCRay ray{};
        ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
        ray.dir_x = directions[i].x, ray.dir_y = directions[i].y, ray.dir_z = directions[i].z;
        ray.tnear = start;
        ray.tfar = maxDistance;
        ray.mask = std::numeric_limits<unsigned>::max();
        rtcOccluded1(rtc, &context, &ray);
        if (ray.tfar >= 0.0f) ++open;  // Embree sets tfar to -inf on a hit
    }
    return open;
}

constexpr pbr::embree::Plugin kPlugin{pbr::embree::kPluginAbi, buildScene, releaseScene, countUnoccluded};

}  // namespace

extern "C" __attribute__((visibility("default"))) const pbr::embree::Plugin* pbrender_embree_plugin() {
    return &kPlugin;
}
