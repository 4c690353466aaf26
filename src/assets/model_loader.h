// Loads any model file pbrender reads, picking the loader by the file's extension
// (case-insensitive): .gltf/.glb through tinygltf (gltf_loader.h), .obj/.fbx/.ply/.stl/.dae
// through Assimp (assimp_loader.h, docs/other-formats.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "assets/gltf_loader.h"
#include "assets/model.h"

namespace pbr {

enum class ModelFormat { Gltf, Obj, Fbx, Ply, Stl, Dae };

// The format a path's extension names; nullopt for any other extension.
std::optional<ModelFormat> modelFormatFor(const std::filesystem::path& path);

// "OBJ", "glTF", ... (for messages).
const char* modelFormatName(ModelFormat format);

// ".gltf, .glb, .obj, .fbx, .ply, .stl, .dae": the extensions modelFormatFor knows.
std::string supportedModelExtensions();

// "unsupported model format '.xyz'; pbrender reads .gltf, .glb, ..." (the problem, without the
// file).
std::string unsupportedModelFormatProblem(const std::filesystem::path& path);

// Loads `path` with the loader its extension picks. Throws InputError naming the file for an
// unsupported extension, for a glTF scene choice (`options.sceneIndex`/`sceneName`) on a file
// that is not glTF, and for everything the loaders reject.
Model loadModel(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace pbr
