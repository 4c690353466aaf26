// Loads a glTF 2.0 file (.gltf with external or data-URI resources, or .glb) into a Model.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "assets/model.h"

namespace pbr {

// Throws InputError naming the file and the glTF element (e.g. "meshes[2].primitives[0]:
// accessor 7 (POSITION)") for anything malformed: bad JSON, missing files, out-of-range indices,
// node cycles, required extensions pbrender lacks.
// Buffer and image URIs follow the file-access policy of gltf_file_access.h: inside the model's
// folder tree unless `allowExternalPaths`.
// `sceneIndex` or `sceneName` (at most one) picks which of the file's scenes is drawn; by default
// the file's `scene`, else scene 0. A scene the file lacks is an InputError listing its scenes.
struct GltfLoadOptions {
    bool allowExternalPaths = false;
    // Where decoded images are cached across processes (assets/decoded_image_cache.h); empty: none.
    std::filesystem::path imageCacheDir;
    std::optional<size_t> sceneIndex;
    std::string sceneName;
};
Model loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace pbr
