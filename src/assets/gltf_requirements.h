// Reads a glTF file's extensionsRequired without tinygltf, so that a file tinygltf cannot parse
// because of an extension (Draco meshes have indices without a bufferView) still names it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pbr::gltf {

// The document's extensionsRequired (from a .gltf or a GLB's JSON chunk); empty when the file is
// unreadable or not glTF JSON: the caller reports the parse error itself.
std::vector<std::string> declaredRequiredExtensions(const std::filesystem::path& path);

// The JSON text of a .gltf, or of the first (JSON) chunk of a GLB (only that chunk is read);
// empty when there is none. Throws InputError for a file that is not a regular file or is over
// kMaxModelFileBytes.
std::string documentJsonText(const std::filesystem::path& path);

}  // namespace pbr::gltf
