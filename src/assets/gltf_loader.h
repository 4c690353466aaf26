// Loads a glTF 2.0 file (.gltf with external or data-URI resources, or .glb) into a Model.
#pragma once

#include <filesystem>

#include "assets/model.h"

namespace pbr {

// Throws InputError naming the file and the glTF element (e.g. "meshes[2].primitives[0]:
// accessor 7 (POSITION)") for anything malformed: bad JSON, missing files, out-of-range indices,
// node cycles, required extensions pbrender lacks.
// Buffer and image URIs follow the file-access policy of gltf_file_access.h: inside the model's
// folder tree unless `allowExternalPaths`.
struct GltfLoadOptions {
    bool allowExternalPaths = false;
};
Model loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace pbr
