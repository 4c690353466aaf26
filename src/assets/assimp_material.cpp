#include "assets/assimp_material.h"

#include <assimp/ObjMaterial.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "assets/assimp_file_access.h"
#include "assets/image_file.h"
#include "core/error.h"
#include "core/input_file.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

// A texture reference of one material slot as Assimp reports it.
struct AssimpTextureRef {
    fs::path file;        // resolved against the model's folder
    std::string written;  // as the model file writes it (for messages)
    int uvSet = 0;
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
};

std::string assimpMaterialWhere(const AssimpMaterialContext& ctx, const aiMaterial& m) {
    aiString name;
    const bool named = m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0;
    return ctx.file + ": material " +
           (named ? "\"" + std::string(name.C_Str()) + "\"" : "(unnamed)");
}

Wrap assimpWrap(int mode) {
    switch (mode) {
        case aiTextureMapMode_Clamp:
        case aiTextureMapMode_Decal:
            return Wrap::ClampToEdge;
        case aiTextureMapMode_Mirror:
            return Wrap::MirroredRepeat;
        default:
            return Wrap::Repeat;
    }
}

std::optional<float> assimpFloat(const aiMaterial& m, const char* key, unsigned type,
                                 unsigned index) {
    float value = 0.0f;
    if (m.Get(key, type, index, value) != AI_SUCCESS || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<glm::vec3> assimpColor(const aiMaterial& m, const char* key, unsigned type,
                                     unsigned index) {
    aiColor4D c;
    if (aiGetMaterialColor(&m, key, type, index, &c) != AI_SUCCESS) return std::nullopt;
    const glm::vec3 rgb(c.r, c.g, c.b);
    if (!std::isfinite(rgb.x) || !std::isfinite(rgb.y) || !std::isfinite(rgb.z))
        return std::nullopt;
    return rgb;
}

// The first texture of `type`, or nullopt. Embedded textures ("*0") are not read (a warning).
std::optional<AssimpTextureRef> assimpTextureRef(AssimpMaterialContext& ctx, const aiMaterial& m,
                                                 aiTextureType type, const std::string& where) {
    if (m.GetTextureCount(type) == 0) return std::nullopt;
    aiString path;
    aiTextureMapMode modes[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
    unsigned uv = 0;
    if (m.GetTexture(type, 0, &path, nullptr, &uv, nullptr, nullptr, modes) != AI_SUCCESS ||
        path.length == 0)
        return std::nullopt;
    std::string written = path.C_Str();
    const char* kind = aiTextureTypeToString(type);
    if (written[0] == '*' || (ctx.scene && ctx.scene->GetEmbeddedTexture(written.c_str()))) {
        ctx.model->warnings.push_back(
            where + ": " + kind + " texture '" + written +
            "' is embedded in the file; embedded textures are not read (slot left empty)");
        return std::nullopt;
    }
    AssimpTextureRef ref;
    ref.written = written;
    std::replace(written.begin(), written.end(), '\\', '/');  // paths written on Windows
    ref.file = (ctx.folder / fs::path(written)).lexically_normal();
    if (uv > 1) {
        ctx.model->warnings.push_back(where + ": " + kind + " texture uses UV set " +
                                      std::to_string(uv) +
                                      "; pbrender reads sets 0 and 1, set 0 is used");
        uv = 0;
    }
    ref.uvSet = int(uv);
    ref.wrapS = assimpWrap(modes[0]);
    ref.wrapT = assimpWrap(modes[1]);
    return ref;
}

// Decodes a texture file after the file-access checks; throws InputError naming the slot.
ImageData readAssimpTexture(AssimpMaterialContext& ctx, const AssimpTextureRef& ref,
                            aiTextureType type, const std::string& where) {
    const std::string slot =
        where + ": " + aiTextureTypeToString(type) + " texture '" + ref.written + "'";
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(ref.file, ec), ec);
    if (!ctx.allowExternal) {
        const fs::path root = fs::weakly_canonical(fs::absolute(ctx.folder, ec), ec);
        if (!assimpPathInsideFolder(canonical, root))
            throw InputError(slot, "resolves to " + canonical.string() +
                                       ", outside the model's folder " + root.string() +
                                       " (--allow-external-paths reads it)");
    }
    const std::string reason = notRegularFileReason(canonical);
    if (!reason.empty())
        throw InputError(slot, (reason == "not found" ? "no such file" : reason) + " (looked for " +
                                   canonical.string() + ")");
    try {
        ImageData image = loadImageFile(canonical);
        image.name = ref.written;
        if (std::find(ctx.model->files.begin(), ctx.model->files.end(), canonical) ==
            ctx.model->files.end())
            ctx.model->files.push_back(canonical);
        return image;
    } catch (const InputError& e) {
        throw InputError(slot, e.what());
    }
}

int addAssimpImage(AssimpMaterialContext& ctx, const fs::path& key, ImageData image) {
    ctx.model->images.push_back(std::move(image));
    const int index = int(ctx.model->images.size() - 1);
    if (!key.empty()) ctx.imageByFile[key] = index;
    return index;
}

int assimpSampler(AssimpMaterialContext& ctx, const AssimpTextureRef& ref) {
    if (ref.wrapS == Wrap::Repeat && ref.wrapT == Wrap::Repeat) return -1;  // the default sampler
    std::vector<Sampler>& samplers = ctx.model->samplers;
    for (size_t i = 0; i < samplers.size(); ++i)
        if (samplers[i].wrapS == ref.wrapS && samplers[i].wrapT == ref.wrapT) return int(i);
    Sampler s;
    s.wrapS = ref.wrapS;
    s.wrapT = ref.wrapT;
    samplers.push_back(s);
    return int(samplers.size() - 1);
}

// The slot for texture `type`, its file decoded once per model; unused slot when absent.
TextureSlot assimpTextureSlot(AssimpMaterialContext& ctx, const aiMaterial& m, aiTextureType type,
                              const std::string& where) {
    TextureSlot slot;
    const std::optional<AssimpTextureRef> ref = assimpTextureRef(ctx, m, type, where);
    if (!ref) return slot;
    const auto cached = ctx.imageByFile.find(ref->file);
    slot.image = cached != ctx.imageByFile.end()
                     ? cached->second
                     : addAssimpImage(ctx, ref->file, readAssimpTexture(ctx, *ref, type, where));
    slot.texCoord = ref->uvSet;
    slot.sampler = assimpSampler(ctx, *ref);
    return slot;
}

bool isGreyTextureImage(const ImageData& image) {
    for (size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        if (image.rgba[i] != image.rgba[i + 1] || image.rgba[i] != image.rgba[i + 2]) return false;
    return true;
}

// glTF's metallicRoughness image from separate maps: G = roughness, B = metalness (each map's
// first channel, sampled nearest onto the first map's grid); a missing map leaves 255 (the factor
// alone).
ImageData packMetallicRoughness(const ImageData* roughness, const ImageData* metalness) {
    const ImageData& grid = roughness ? *roughness : *metalness;
    ImageData out;
    out.name = (roughness ? roughness->name : "") + (roughness && metalness ? "+" : "") +
               (metalness ? metalness->name : "");
    out.width = grid.width;
    out.height = grid.height;
    out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 255);
    auto sample = [&](const ImageData& from, int x, int y) {
        const int sx = int(int64_t(x) * from.width / out.width),
                  sy = int(int64_t(y) * from.height / out.height);
        return from.rgba[(size_t(sy) * size_t(from.width) + size_t(sx)) * 4];
    };
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            uint8_t* texel = &out.rgba[(size_t(y) * size_t(out.width) + size_t(x)) * 4];
            if (roughness) texel[1] = sample(*roughness, x, y);
            if (metalness) texel[2] = sample(*metalness, x, y);
        }
    return out;
}

void readAssimpMetallicRoughness(AssimpMaterialContext& ctx, const aiMaterial& m,
                                 const std::string& where, Material& out) {
    const std::optional<AssimpTextureRef> rough =
        assimpTextureRef(ctx, m, aiTextureType_DIFFUSE_ROUGHNESS, where);
    const std::optional<AssimpTextureRef> metal =
        assimpTextureRef(ctx, m, aiTextureType_METALNESS, where);
    const std::optional<float> metallic = assimpFloat(m, AI_MATKEY_METALLIC_FACTOR);
    const std::optional<float> roughness = assimpFloat(m, AI_MATKEY_ROUGHNESS_FACTOR);
    const std::optional<float> shininess = assimpFloat(m, AI_MATKEY_SHININESS);
    // A map without its factor is used alone (factor 1); no metalness at all is a dielectric.
    out.metallicFactor = metallic ? *metallic : metal ? 1.0f : 0.0f;
    out.roughnessFactor = roughness   ? *roughness
                          : rough     ? 1.0f
                          : shininess ? roughnessFromPhongExponent(*shininess)
                                      : 1.0f;
    out.metallicFactor = std::clamp(out.metallicFactor, 0.0f, 1.0f);
    out.roughnessFactor = std::clamp(out.roughnessFactor, 0.0f, 1.0f);
    if (!rough && !metal) return;
    std::optional<ImageData> roughImage, metalImage;
    if (rough) roughImage = readAssimpTexture(ctx, *rough, aiTextureType_DIFFUSE_ROUGHNESS, where);
    if (metal) metalImage = readAssimpTexture(ctx, *metal, aiTextureType_METALNESS, where);
    out.metallicRoughness.image =
        addAssimpImage(ctx, {},
                       packMetallicRoughness(roughImage ? &*roughImage : nullptr,
                                             metalImage ? &*metalImage : nullptr));
    const AssimpTextureRef& first = rough ? *rough : *metal;
    out.metallicRoughness.texCoord = first.uvSet;
    out.metallicRoughness.sampler = assimpSampler(ctx, first);
}

// OBJ's `norm` (a normal map), else `map_Bump`/`bump` when it holds a normal map (as Blender's
// exporter writes them); a grey height map is not a normal map and is left out with a warning.
void readAssimpNormalMap(AssimpMaterialContext& ctx, const aiMaterial& m, const std::string& where,
                         Material& out) {
    out.normal = assimpTextureSlot(ctx, m, aiTextureType_NORMALS, where);
    aiTextureType used = aiTextureType_NORMALS;
    if (!out.normal.present()) {
        const std::optional<AssimpTextureRef> bump =
            assimpTextureRef(ctx, m, aiTextureType_HEIGHT, where);
        if (!bump) return;
        ImageData image = readAssimpTexture(ctx, *bump, aiTextureType_HEIGHT, where);
        if (isGreyTextureImage(image)) {
            ctx.model->warnings.push_back(
                where + ": bump texture '" + bump->written +
                "' is a grey height map; only normal maps are used (left out)");
            return;
        }
        out.normal.image = addAssimpImage(ctx, {}, std::move(image));
        out.normal.texCoord = bump->uvSet;
        out.normal.sampler = assimpSampler(ctx, *bump);
        used = aiTextureType_HEIGHT;
    }
    if (const std::optional<float> scale = assimpFloat(m, AI_MATKEY_OBJ_BUMPMULT(used, 0)))
        out.normalScale = *scale;
}

}  // namespace

float roughnessFromPhongExponent(float ns) {
    return std::sqrt(std::sqrt(2.0f / (std::max(ns, 0.0f) + 2.0f)));
}

Material convertAssimpMaterial(AssimpMaterialContext& ctx, const aiMaterial& m) {
    const std::string where = assimpMaterialWhere(ctx, m);
    Material out;
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();

    const std::optional<glm::vec3> base = assimpColor(m, AI_MATKEY_BASE_COLOR);
    const std::optional<glm::vec3> diffuse = assimpColor(m, AI_MATKEY_COLOR_DIFFUSE);
    const glm::vec3 rgb = glm::clamp(base      ? *base
                                     : diffuse ? *diffuse
                                               : glm::vec3(1.0f),
                                     0.0f, 1.0f);
    const float opacity = std::clamp(assimpFloat(m, AI_MATKEY_OPACITY).value_or(1.0f), 0.0f, 1.0f);
    out.baseColorFactor = glm::vec4(rgb, opacity);
    if (opacity < 1.0f) out.alphaMode = AlphaMode::Blend;
    if (opacity == 0.0f)
        ctx.model->warnings.push_back(where +
                                      ": opacity is 0 (d 0 or Tr 1), so it is invisible; some "
                                      "exporters write Tr meaning opacity");
    out.baseColor = assimpTextureSlot(ctx, m, aiTextureType_BASE_COLOR, where);
    if (!out.baseColor.present())
        out.baseColor = assimpTextureSlot(ctx, m, aiTextureType_DIFFUSE, where);

    readAssimpMetallicRoughness(ctx, m, where, out);

    glm::vec3 emissive = assimpColor(m, AI_MATKEY_COLOR_EMISSIVE).value_or(glm::vec3(0.0f));
    emissive = glm::max(emissive, glm::vec3(0.0f)) *
               std::max(assimpFloat(m, AI_MATKEY_EMISSIVE_INTENSITY).value_or(1.0f), 0.0f);
    out.emissive = assimpTextureSlot(ctx, m, aiTextureType_EMISSIVE, where);
    if (out.emissive.present() && emissive == glm::vec3(0.0f))
        emissive = glm::vec3(1.0f);  // map_Ke alone
    const float peak = std::max({emissive.x, emissive.y, emissive.z});
    if (peak > 1.0f) {  // glTF factors stay in [0, 1]; the rest is KHR_materials_emissive_strength
        out.emissiveFactor = emissive / peak;
        out.emissiveStrength = peak;
    } else {
        out.emissiveFactor = emissive;
    }

    readAssimpNormalMap(ctx, m, where, out);
    out.occlusion = assimpTextureSlot(ctx, m, aiTextureType_AMBIENT_OCCLUSION, where);
    int twoSided = 0;
    if (m.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS) out.doubleSided = twoSided != 0;
    return out;
}

}  // namespace pbr
