#include "occlusion/occlusion_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "occlusion/embree_plugin.h"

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
    const embree::Plugin& embree = embree::plugin();
    void* scene = nullptr;
    ~Impl() {
        if (scene) embree.releaseScene(scene);
    }
};

OcclusionTracer::OcclusionTracer(std::span<const OccluderMesh> meshes) : impl_(std::make_unique<Impl>()) {
    std::string error;
    impl_->scene = impl_->embree.buildScene(meshes.data(), meshes.size(), error);
    if (!impl_->scene) throw RenderError("Embree: " + error);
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
    // Directions in batches, each traced by the module in one call.
    constexpr int kBatch = 64;
    std::array<glm::vec3, kBatch> directions;
    int open = 0;
    for (int first = 0; first < samples; first += kBatch) {
        const int count = std::min(kBatch, samples - first);
        for (int k = 0; k < count; ++k) {
            const glm::vec3 local = cosineHemisphereDirection(first + k, samples, u, v);
            directions[size_t(k)] = local.x * t + local.y * b + local.z * normal;
        }
        open += impl_->embree.countUnoccluded(impl_->scene, point, directions.data(), count, start, maxDistance);
    }
    return float(open) / float(samples);
}

}  // namespace pbr
