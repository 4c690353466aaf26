#include "assets/model_loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "assets/assimp_loader.h"
#include "core/error.h"

namespace pbr {
namespace {

constexpr std::array<std::pair<const char*, ModelFormat>, 7> kModelExtensions = {{
    {".gltf", ModelFormat::Gltf},
    {".glb", ModelFormat::Gltf},
    {".obj", ModelFormat::Obj},
    {".fbx", ModelFormat::Fbx},
    {".ply", ModelFormat::Ply},
    {".stl", ModelFormat::Stl},
    {".dae", ModelFormat::Dae},
}};

}  // namespace

std::optional<ModelFormat> modelFormatFor(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const auto& [known, format] : kModelExtensions)
        if (ext == known) return format;
    return std::nullopt;
}

const char* modelFormatName(ModelFormat format) {
    switch (format) {
        case ModelFormat::Gltf:
            return "glTF";
        case ModelFormat::Obj:
            return "OBJ";
        case ModelFormat::Fbx:
            return "FBX";
        case ModelFormat::Ply:
            return "PLY";
        case ModelFormat::Stl:
            return "STL";
        case ModelFormat::Dae:
            return "COLLADA (DAE)";
    }
    return "unknown";
}

std::string supportedModelExtensions() {
    std::string list;
    for (const auto& [ext, format] : kModelExtensions)
        list += (list.empty() ? "" : ", ") + std::string(ext);
    return list;
}

std::string unsupportedModelFormatProblem(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    return (ext.empty() ? std::string("no file extension")
                        : "unsupported model format '" + ext + "'") +
           "; pbrender reads " + supportedModelExtensions() + " (chosen by extension)";
}

Model loadModel(const std::filesystem::path& path, const GltfLoadOptions& options) {
    const std::optional<ModelFormat> format = modelFormatFor(path);
    if (!format) throw InputError(path.string(), unsupportedModelFormatProblem(path));
    if (*format == ModelFormat::Gltf) return loadGltf(path, options);
    if (options.sceneIndex || !options.sceneName.empty())
        throw InputError(
            path.string(),
            std::string("a scene choice picks one of a glTF file's scenes; this file is ") +
                modelFormatName(*format) + ", not glTF");
    return loadAssimp(path, {.allowExternalPaths = options.allowExternalPaths});
}

}  // namespace pbr
