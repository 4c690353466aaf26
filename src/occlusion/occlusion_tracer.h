// Ambient occlusion by ray casting on the CPU (Embree 3): the fraction of cosine-weighted
// directions above a point that leave the scene's triangles unhit within a distance.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <vector>

namespace pbr {

// World-space triangles (three indices each) that block rays.
struct OccluderMesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
};

class OcclusionTracer {
  public:
    // Builds one Embree scene over `meshes` (Embree's parallel BVH build; robust mode, so that
    // rays through shared edges do not slip between triangles).
    explicit OcclusionTracer(std::span<const OccluderMesh> meshes);
    ~OcclusionTracer();
    OcclusionTracer(const OcclusionTracer&) = delete;
    OcclusionTracer& operator=(const OcclusionTracer&) = delete;

    // (1/π) ∫ V(ω) cos θ dω over the hemisphere around `normal` (unit length), estimated with
    // `samples` cosine-weighted rays from `point` that count as occluded when they hit a triangle
    // (either side) between `start` and `maxDistance`. The rays are a Hammersley set rotated by a
    // hash of `seed` (Cranley-Patterson), so a point's value depends on its seed only, never on
    // thread scheduling. Thread-safe.
    float visibility(const glm::vec3& point, const glm::vec3& normal, int samples, float start,
                     float maxDistance, uint64_t seed) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Direction i of `samples` cosine-weighted directions around +Z, rotated by (u, v) in [0, 1)².
glm::vec3 cosineHemisphereDirection(int i, int samples, float u, float v);

}  // namespace pbr
