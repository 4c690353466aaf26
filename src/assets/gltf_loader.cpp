// loadGltf: parse with tinygltf, check extensions, then convert materials, meshes and the scene.
#include "assets/gltf_loader.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <string_view>

#include "assets/gltf_animation.h"
#include "assets/gltf_context.h"
#include "assets/gltf_deform.h"
#include "assets/gltf_draco.h"
#include "assets/gltf_meshopt.h"
#include "assets/gltf_file_access.h"
#include "assets/gltf_image.h"
#include "assets/gltf_material.h"
#include "assets/gltf_mesh.h"
#include "assets/gltf_requirements.h"
#include "assets/gltf_rewrite.h"
#include "assets/gltf_scene.h"
#include "assets/gltf_variants.h"
#include "core/input_file.h"
#include "core/json_text.h"

namespace pbr {
namespace {

// Extensions whose data this loader reads; every other one is ignored (or rejected if required).
constexpr std::array<std::string_view, 17> kSupportedExtensions = {
    "EXT_mesh_gpu_instancing",  "EXT_meshopt_compression",    "KHR_draco_mesh_compression",
    "KHR_lights_punctual",      "KHR_materials_anisotropy",   "KHR_materials_clearcoat",
    "KHR_materials_emissive_strength", "KHR_materials_ior",   "KHR_materials_iridescence",
    "KHR_materials_sheen",      "KHR_materials_specular",     "KHR_materials_transmission",
    "KHR_materials_unlit",      "KHR_materials_variants",     "KHR_materials_volume",
    "KHR_mesh_quantization",
    "KHR_texture_transform"};

bool supported(const std::string& ext) {
    return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), ext) !=
           kSupportedExtensions.end();
}

bool isBinaryGltf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    return in.read(magic, 4) && std::string_view(magic, 4) == "glTF";
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// A required extension pbrender lacks is bad input (exit 2) that names the extension.
void rejectUnsupportedRequired(const std::vector<std::string>& required, const std::string& file) {
    std::vector<std::string> missing;
    for (const std::string& ext : required)
        if (!supported(ext)) missing.push_back(ext);
    if (!missing.empty())
        throw InputError(file, "requires unsupported extension" + std::string(missing.size() > 1 ? "s " : " ") +
                                   joined(missing) + " (extensionsRequired)");
}

void checkExtensions(const tinygltf::Model& doc, const std::string& file, std::vector<std::string>& warnings) {
    rejectUnsupportedRequired(doc.extensionsRequired, file);
    std::vector<std::string> ignored;
    for (const std::string& ext : doc.extensionsUsed)
        if (!supported(ext) && std::find(ignored.begin(), ignored.end(), ext) == ignored.end() &&
            std::find(doc.extensionsRequired.begin(), doc.extensionsRequired.end(), ext) ==
                doc.extensionsRequired.end())
            ignored.push_back(ext);
    if (!ignored.empty())
        warnings.push_back(file + ": ignoring unsupported extension" + (ignored.size() > 1 ? "s " : " ") +
                           joined(ignored));
}

// glTF 1.0 (and any future 3.x) files differ in structure; reading them as 2.0 gives nonsense.
void checkAssetVersion(const tinygltf::Model& doc, const std::string& file) {
    const std::string& v = doc.asset.version;
    if (v.size() < 3 || v.compare(0, 2, "2.") != 0)
        throw InputError(file, "asset.version is '" + v + "'; pbrender reads glTF 2.x files");
    const std::string& min = doc.asset.minVersion;
    if (!min.empty() && min != "2.0")
        throw InputError(file, "asset.minVersion is '" + min + "'; pbrender reads glTF 2.0");
}

// tinygltf passes nlohmann's exception text on; for a .gltf that is not valid JSON, read it with
// the project's JSON reader instead, which locates the problem (FILE:LINE:COL, or the pointer).
[[noreturn]] void throwLoadError(const std::filesystem::path& path, const std::string& err) {
    const std::string file = path.string();
    if (!isBinaryGltf(path)) {
        std::ifstream in(path, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        parseJsonText(text, file);  // throws a located JsonTextError when the JSON is bad
    }
    std::string message =
        trimmed(withoutJsonExceptionPrefix(err.empty() ? "cannot parse glTF" : err));
    if (message.find("\"asset\" object not found") != std::string::npos)
        message = "not a glTF 2.0 file: " + message;
    throw InputError(file, message);
}

// Parses the file, or, when `rewrittenJson` is not empty (compression extensions' parts moved aside
// by rewriteForTinygltf), the file with that JSON. The file itself is read through `callbacks`
// either way, so the file-access policy sees it first.
bool parseDocument(tinygltf::TinyGLTF& loader, const tinygltf::FsCallbacks& callbacks,
                   const std::filesystem::path& path, const std::string& rewrittenJson, tinygltf::Model& doc,
                   std::string& err, std::string& warn) {
    const std::string file = path.string();
    const bool binary = isBinaryGltf(path);
    if (rewrittenJson.empty())
        return binary ? loader.LoadBinaryFromFile(&doc, &err, &warn, file)
                      : loader.LoadASCIIFromFile(&doc, &err, &warn, file);
    std::vector<unsigned char> bytes;
    if (!callbacks.ReadWholeFile(&bytes, &err, file, callbacks.user_data)) return false;
    const std::string baseDir = path.parent_path().string();
    if (!binary)
        return loader.LoadASCIIFromString(&doc, &err, &warn, rewrittenJson.data(),
                                          unsigned(rewrittenJson.size()), baseDir);
    const std::string glb = gltf::replaceGlbJson(std::string(bytes.begin(), bytes.end()), rewrittenJson);
    return loader.LoadBinaryFromMemory(&doc, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                       unsigned(glb.size()), baseDir);
}

}  // namespace

Model loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
    const std::string file = path.string();
    const std::string reason = notRegularFileReason(path);
    if (reason == "not found") throw InputError(file, "no such file");
    if (!reason.empty()) throw InputError(file, reason + "; expected a glTF model (.gltf or .glb)");

    std::error_code ec;
    gltf::FileAccess access{std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec)
                                .parent_path(),
                            options.allowExternalPaths, {}, {}};
    const std::string json = gltf::documentJsonText(path);
    gltf::checkUris(file, json, access);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&gltf::keepEncodedImage, nullptr);
    // Our callbacks: the file-access policy, regular files only, paths taken literally (tinygltf's
    // default expands them with wordexp(3)).
    const tinygltf::FsCallbacks callbacks = gltf::fileCallbacks(access);
    loader.SetFsCallbacks(callbacks);
    tinygltf::Model doc;
    std::string err, warn;
    const bool ok = parseDocument(loader, callbacks, path, gltf::rewriteForTinygltf(json), doc, err, warn);
    // A refused read: tinygltf only warns about images it could not read, so check either way.
    if (!access.violation.empty()) throw InputError(file, access.violation);
    if (!ok) {
        // tinygltf rejects some extensions' data (e.g. an indices accessor without a bufferView)
        // before we see extensionsRequired; name the extension, not the symptom.
        rejectUnsupportedRequired(gltf::declaredRequiredExtensions(path), file);
        throwLoadError(path, err);
    }

    Model model;
    model.source = path;
    model.files = access.filesRead;
    size_t start = 0;
    for (std::string w = trimmed(warn); start < w.size();) {
        const size_t end = std::min(w.find('\n', start), w.size());
        if (end > start) model.warnings.push_back(file + ": " + w.substr(start, end - start));
        start = end + 1;
    }
    checkAssetVersion(doc, file);
    checkExtensions(doc, file, model.warnings);

    gltf::decodeMeshoptBufferViews(doc, file);
    gltf::decodeDracoPrimitives(doc, file);
    std::optional<DecodedImageCache> imageCache;
    if (!options.imageCacheDir.empty()) imageCache.emplace(options.imageCacheDir);
    const gltf::Context ctx{doc, file, &model.warnings, imageCache ? &*imageCache : nullptr};
    gltf::convertMaterials(ctx, model);
    model.variants = gltf::readVariantNames(ctx);
    model.meshes.reserve(doc.meshes.size());
    for (size_t i = 0; i < doc.meshes.size(); ++i)
        model.meshes.push_back(gltf::convertMesh(ctx, i, model.materials, model.variants.size()));
    gltf::flattenScene(ctx, gltf::pickScene(ctx, options), model);
    gltf::convertSkins(ctx, model);
    gltf::convertAnimations(ctx, model);
    gltf::bindDeformers(ctx, model);
    return model;
}

}  // namespace pbr
