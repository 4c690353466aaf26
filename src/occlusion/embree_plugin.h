// Embree 3, loaded on first use: only renders that bake ambient occlusion cast rays, so Embree
// (and TBB, which it starts) live in pbrender-embree.so (src/plugins/embree_plugin.cpp), which
// the executable dlopens then (core/plugin_module.h). Linked in, they cost every start, even
// `pbrender --version`, ~6 ms.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <string>

#include "occlusion/occlusion_tracer.h"

namespace pbr::embree {

inline constexpr int kPluginAbi = 1;  // bump when Plugin changes

// What the module exports (pbrender_embree_plugin()). Both sides are built from the same tree
// with the same compiler; the ABI number guards against a stale module.
struct Plugin {
    int abi;
    // One scene over every triangle of `meshes` (robust mode, so that rays through shared edges
    // do not slip between triangles; Embree's parallel BVH build). nullptr with `error` set.
    void* (*buildScene)(const OccluderMesh* meshes, std::size_t meshCount, std::string& error);
    void (*releaseScene)(void* scene);
    // How many of the `count` rays from `origin` along `directions` hit no triangle (either
    // side) between `start` and `maxDistance`. Thread-safe.
    int (*countUnoccluded)(const void* scene, const glm::vec3& origin, const glm::vec3* directions, int count,
                           float start, float maxDistance);
};

// Loads the module on first use ($PBRENDER_EMBREE_PLUGIN, beside the executable, ../lib/pbrender,
// the build folder); throws RenderError naming the places tried.
const Plugin& plugin();

}  // namespace pbr::embree
