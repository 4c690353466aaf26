// Per-vertex ambient occlusion of a loaded scene, traced at load time (docs/shading.md, "Baked
// ambient occlusion"): each vertex of each drawn instance gets the cosine-weighted fraction of its
// hemisphere that the scene's static geometry leaves open within a distance.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/loaded_scene.h"

namespace pbr {

struct BakedOcclusion {
    std::vector<float> values;  // one per baked vertex, grouped by (model, instance, primitive)
    // First element in `values` of [model][instance][primitive]; -1 where nothing was baked.
    std::vector<std::vector<std::vector<int64_t>>> first;
    double milliseconds = 0.0;  // tracer build + rays
    size_t rays = 0;

    int64_t firstOf(size_t model, size_t instance, size_t primitive) const {
        if (model >= first.size() || instance >= first[model].size() ||
            primitive >= first[model][instance].size())
            return -1;
        return first[model][instance][primitive];
    }
};

// Whether a primitive of a drawn instance receives baked occlusion: a triangle list of a static
// (neither skinned nor morphed) instance whose material has no occlusion texture.
bool receivesBakedOcclusion(const Model& model, const MeshInstance& instance,
                            const Primitive& primitive);

// Bakes every visible model's receiving primitives against the occluders: the triangles of every
// visible static instance whose material is not alpha-blended (masked ones block as opaque).
// Rays start 1e-4 × the scene diagonal off the vertex along its normal and reach
// `relativeDistance` × the diagonal of the visible models' bounds.
BakedOcclusion bakeAmbientOcclusion(const LoadedScene& scene, int samples, float relativeDistance);

// Changes when anything the bake depends on changes: geometry (contentId), transforms, visibility,
// samples and distance. Poses and material factors of a frame sequence keep it.
uint64_t ambientOcclusionBakeKey(const LoadedScene& scene);

}  // namespace pbr
