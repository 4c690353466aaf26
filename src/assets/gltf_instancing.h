// EXT_mesh_gpu_instancing: a node that draws its mesh many times, each instance with its own
// TRANSLATION / ROTATION / SCALE (per-instance accessors) under the node's transform.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "assets/gltf_context.h"

namespace pbr::gltf {

// The instance transforms (T·R·S, local to the node) of nodes[index], or empty when the node
// has no EXT_mesh_gpu_instancing. Throws InputError "<file>: nodes[i]: EXT_mesh_gpu_instancing:
// accessor N (ROTATION): ..." for an accessor out of range, of the wrong type or component type
// (TRANSLATION and SCALE float VEC3; ROTATION float or normalized byte/short VEC4), counts that
// differ, or a value that is not finite.
std::vector<glm::mat4> instanceTransforms(const Context& ctx, size_t index);

}  // namespace pbr::gltf
