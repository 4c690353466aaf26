// The glTF node hierarchy → world-placed MeshInstances, KHR_lights_punctual lights and cameras.
#pragma once

#include <glm/glm.hpp>

#include "assets/gltf_context.h"
#include "assets/gltf_loader.h"
#include "assets/model.h"

namespace pbr::gltf {

// Node `index` as the file defines it (children, TRS or matrix); the parent is filled in later.
Node readNode(const Context& ctx, size_t index);

// The scene `options` asks for (index or name), else the file's default `scene`, else 0; -1 when
// the file has no scenes and none is asked for. A scene the file lacks throws, listing them.
int pickScene(const Context& ctx, const GltfLoadOptions& options);

// Fills model.nodes, then walks scenes[scene] (every root node when `scene` is -1) and appends
// instances, lights and cameras (each with its node index) to `model`. A node cycle, a node with
// two parents, or an out-of-range index throws.
void flattenScene(const Context& ctx, int scene, Model& model);

}  // namespace pbr::gltf
