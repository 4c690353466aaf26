// The JSON tinygltf is given for files that use compression extensions: tinygltf refuses parts
// of them that are valid glTF, so those parts are moved where it does not look, and the
// extensions' decoders (gltf_draco.h, gltf_meshopt.h) take them from there.
#pragma once

#include <string>

namespace pbr::gltf {

// The glTF JSON `text` with
// - each KHR_draco_mesh_compression primitive's "indices" moved into its extension object
//   (tinygltf refuses an indices accessor without a bufferView, which these have);
// - each EXT_meshopt_compression fallback buffer without a uri given a 1-byte data URI, its
//   real byteLength kept in its extension object as "byteLength" (tinygltf would read the
//   model's folder, or a GLB's BIN chunk, as its data);
// or "" when the document needs neither.
std::string rewriteForTinygltf(const std::string& text);

// A GLB with its JSON chunk replaced by `json` (the other chunks unchanged); `glb` must hold a
// GLB whose JSON chunk lies inside it (documentJsonText has read it).
std::string replaceGlbJson(const std::string& glb, const std::string& json);

}  // namespace pbr::gltf
