// KHR_draco_mesh_compression: primitives whose geometry is a Draco-compressed bufferView. The
// compressed data is decoded (Google's Draco library) into new buffers before the meshes are
// converted, so every later step (accessor validation, conversion) reads plain accessors. (The
// primitive's `indices` were moved into the extension object by rewriteForTinygltf.)
#pragma once

#include <tiny_gltf.h>

#include <string>

namespace pbr::gltf {

// Decodes every primitive with KHR_draco_mesh_compression in `doc`: the decoded indices and
// attributes go into new buffers and bufferViews, and the primitive's accessors are pointed at
// them. Throws InputError "<file>: meshes[i] primitives[j]: KHR_draco_mesh_compression: ..." for
// a bad bufferView, undecodable data, an attribute missing from the Draco mesh, or counts or
// component counts that disagree with the accessors.
void decodeDracoPrimitives(tinygltf::Model& doc, const std::string& file);

}  // namespace pbr::gltf
