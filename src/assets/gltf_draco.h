// KHR_draco_mesh_compression: primitives whose geometry is a Draco-compressed bufferView. The
// compressed data is decoded (Google's Draco library) into new buffers before the meshes are
// converted, so every later step (accessor validation, conversion) reads plain accessors.
#pragma once

#include <tiny_gltf.h>

#include <string>

namespace pbr::gltf {

// tinygltf refuses an `indices` accessor without a bufferView, which every Draco primitive has.
// Returns the glTF JSON `text` with each Draco primitive's "indices" moved into its extension
// object (where decodeDracoPrimitives finds it), or "" when no primitive needs that.
std::string hideDracoIndices(const std::string& text);

// A GLB with its JSON chunk replaced by `json` (the other chunks unchanged); `glb` must hold a
// GLB whose JSON chunk lies inside it (documentJsonText has read it).
std::string replaceGlbJson(const std::string& glb, const std::string& json);

// Decodes every primitive with KHR_draco_mesh_compression in `doc`: the decoded indices and
// attributes go into new buffers and bufferViews, and the primitive's accessors are pointed at
// them. Throws InputError "<file>: meshes[i] primitives[j]: KHR_draco_mesh_compression: ..." for
// a bad bufferView, undecodable data, an attribute missing from the Draco mesh, or counts or
// component counts that disagree with the accessors.
void decodeDracoPrimitives(tinygltf::Model& doc, const std::string& file);

}  // namespace pbr::gltf
