// Loads OBJ (+MTL), FBX, PLY, STL and COLLADA (DAE) files through Assimp into the same Model the
// glTF loader produces: triangle lists with normals, tangents where a normal map needs them,
// metallic-roughness materials, +Y up and metres (docs/other-formats.md).
#pragma once

#include <filesystem>
#include <optional>

#include "assets/model.h"

namespace pbr {

struct AssimpLoadOptions {
    bool allowExternalPaths = false;  // files outside the model's folder (--allow-external-paths)
};

// Throws InputError naming the file (and Assimp's message, or the material and texture) when
// the file is missing, cannot be parsed, or refers to files that cannot be read.
Model loadAssimp(const std::filesystem::path& path, const AssimpLoadOptions& options = {});

// The rotation taking a file's axes to glTF's (+Y up, +Z front, +X right) from FBX-style axis
// metadata: axis indices 0..2 (x, y, z) and signs ±1 for the up, front and right ("coord") axes.
// Nullopt when they are not three distinct axes.
std::optional<glm::mat4> axisConversionMatrix(int up, int upSign, int front, int frontSign,
                                              int coord, int coordSign);

}  // namespace pbr
