// Assimp materials (OBJ/MTL, FBX, PLY, STL, DAE) → glTF metallic-roughness pbr::Material, with
// their texture files decoded into Model::images. The mapping is documented key by key in
// docs/other-formats.md. Internal to assets/.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "assets/model.h"

struct aiMaterial;
struct aiScene;

namespace pbr {

// Roughness for a Phong/Blinn specular exponent Ns: the Beckmann slope α = sqrt(2 / (Ns + 2))
// (Walter et al. 2007), and glTF roughness = sqrt(α) since pbrender's GGX uses α = roughness².
float roughnessFromPhongExponent(float ns);

struct AssimpMaterialContext {
    std::string file;              // the model file, prefixes messages
    std::filesystem::path folder;  // texture paths are relative to it
    bool allowExternal = false;    // texture files outside `folder` (--allow-external-paths)
    const aiScene* scene = nullptr;
    Model* model = nullptr;  // receives images, samplers, files and warnings
    std::map<std::filesystem::path, int> imageByFile;  // decoded texture files → Model::images
};

// Converts one material. Texture files are read once per model (imageByFile); OBJ's separate
// roughness (map_Pr) and metalness (map_Pm) maps are packed into one metallicRoughness image
// (G = roughness, B = metalness). Throws InputError naming the file, material and texture when a
// texture is missing, unreadable or outside the model's folder.
Material convertAssimpMaterial(AssimpMaterialContext& ctx, const aiMaterial& source);

}  // namespace pbr
