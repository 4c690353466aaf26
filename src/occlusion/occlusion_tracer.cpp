#include "occlusion/occlusion_tracer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace pbr {

namespace {

// SplitMix64: decorrelates neighbouring seeds (vertex indices) into rotations.
uint64_t occlusionSeedMix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

float occlusionUnitFloat(uint64_t bits) {
    return float(bits >> 40) * (1.0f / 16777216.0f);
}

float occlusionRadicalInverse(uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10f;
}

// Orthonormal basis around a unit normal (Duff et al. 2017).
void occlusionBasis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace

struct OcclusionTracer::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

OcclusionTracer::OcclusionTracer(std::span<const OccluderMesh> meshes)
    : impl_(std::make_unique<Impl>()) {
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device)
        throw RenderError("Embree: cannot create a device (error " +
                          std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    for (const OccluderMesh& mesh : meshes) {
        if (mesh.indices.size() < 3 || mesh.positions.empty()) continue;
        RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // rtcSetNewGeometryBuffer pads and aligns as Embree needs (16 bytes readable past the end).
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), mesh.positions.size()));
        for (size_t i = 0; i < mesh.positions.size(); ++i)
            for (int c = 0; c < 3; ++c) vertices[3 * i + size_t(c)] = mesh.positions[i][c];
        const size_t triangles = mesh.indices.size() / 3;
        auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangles));
        std::copy(mesh.indices.begin(), mesh.indices.begin() + std::ptrdiff_t(3 * triangles),
                  indices);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(impl_->scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(impl_->scene);  // parallel BVH build
    // Checked here rather than thrown from Embree's error callback, which would unwind through C.
    if (const RTCError error = rtcGetDeviceError(impl_->device); error != RTC_ERROR_NONE)
        throw RenderError("Embree could not build the ambient-occlusion scene (error " +
                          std::to_string(int(error)) + ")");
}

OcclusionTracer::~OcclusionTracer() = default;

glm::vec3 cosineHemisphereDirection(int i, int samples, float u, float v) {
    float u1 = (float(i) + 0.5f) / float(samples) + u;
    float u2 = occlusionRadicalInverse(uint32_t(i)) + v;
    u1 -= std::floor(u1);
    u2 -= std::floor(u2);
    // Malley's method: uniform on the unit disc, projected up to the hemisphere.
    const float r = std::sqrt(u1);
    const float phi = 6.28318530717958647692f * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u1))};
}

float OcclusionTracer::visibility(const glm::vec3& point, const glm::vec3& normal, int samples,
                                  float start, float maxDistance, uint64_t seed) const {
    if (samples <= 0) return 1.0f;
    const uint64_t h = occlusionSeedMix(seed);
    const float u = occlusionUnitFloat(h), v = occlusionUnitFloat(occlusionSeedMix(h));
    glm::vec3 t, b;
    occlusionBasis(normal, t, b);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    int open = 0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 local = cosineHemisphereDirection(i, samples, u, v);
        const glm::vec3 dir = local.x * t + local.y * b + local.z * normal;
        RTCRay ray{};
        ray.org_x = point.x, ray.org_y = point.y, ray.org_z = point.z;
        ray.dir_x = dir.x, ray.dir_y = dir.y, ray.dir_z = dir.z;
        ray.tnear = start;
        ray.tfar = maxDistance;
        ray.mask = std::numeric_limits<unsigned>::max();
        rtcOccluded1(impl_->scene, &context, &ray);
        if (ray.tfar >= 0.0f) ++open;  // Embree sets tfar to -inf on a hit
    }
    return float(open) / float(samples);
}

}  // namespace pbr
