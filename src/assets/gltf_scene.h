// The glTF node hierarchy → world-placed MeshInstances, KHR_lights_punctual lights and cameras.
#pragma once

#include <glm/glm.hpp>

#include "assets/gltf_context.h"
#include "assets/model.h"

namespace pbr::gltf {

// Node `index` as the file defines it (children, TRS or matrix); the parent is filled in later.
Node readNode(const Context& ctx, size_t index);

// Fills model.nodes, then walks the default scene (else scene 0, else every root node) and
// appends instances, lights and cameras (each with its node index) to `model`. A node cycle, a node with two parents, or an out-of-range index throws.
void flattenScene(const Context& ctx, Model& model);

}  // namespace pbr::gltf
