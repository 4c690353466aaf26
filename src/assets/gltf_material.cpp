#include "assets/gltf_material.h"

#include "assets/gltf_image.h"
#include "assets/gltf_material_extensions.h"
#include "assets/gltf_texture_slots.h"

namespace pbr::gltf {
namespace {

Wrap toWrap(const Context& ctx, const std::string& where, int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
        default: fail(ctx, where, "unknown wrap mode " + std::to_string(mode));
    }
}

Sampler toSampler(const Context& ctx, const tinygltf::Sampler& s, size_t index) {
    const std::string where = element("samplers", index, s.name);
    Sampler out;
    out.magFilter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
    switch (s.minFilter) {
        case -1: break;  // undefined: keep the trilinear default
        case TINYGLTF_TEXTURE_FILTER_NEAREST: out.minFilter = Filter::Nearest; out.mipmaps = false; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: out.minFilter = Filter::Linear; out.mipmaps = false; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            out.minFilter = Filter::Nearest; out.mipFilter = Filter::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            out.minFilter = Filter::Linear; out.mipFilter = Filter::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            out.minFilter = Filter::Nearest; out.mipFilter = Filter::Linear; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
            out.minFilter = Filter::Linear; out.mipFilter = Filter::Linear; break;
        default: fail(ctx, where, "unknown minFilter " + std::to_string(s.minFilter));
    }
    if (s.magFilter != -1 && s.magFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
        s.magFilter != TINYGLTF_TEXTURE_FILTER_LINEAR)
        fail(ctx, where, "unknown magFilter " + std::to_string(s.magFilter));
    out.wrapS = toWrap(ctx, where, s.wrapS);
    out.wrapT = toWrap(ctx, where, s.wrapT);
    return out;
}

AlphaMode toAlphaMode(const Context& ctx, const std::string& where, const std::string& mode) {
    if (mode == "OPAQUE" || mode.empty()) return AlphaMode::Opaque;
    if (mode == "MASK") return AlphaMode::Mask;
    if (mode == "BLEND") return AlphaMode::Blend;
    fail(ctx, where, "unknown alphaMode \"" + mode + "\"");
}

Material toMaterial(const Context& ctx, const tinygltf::Material& m, size_t index, TextureSlotBuilder& slots) {
    const std::string where = element("materials", index, m.name);
    const auto& pbr = m.pbrMetallicRoughness;
    Material out;
    out.name = m.name;
    if (pbr.baseColorFactor.size() == 4)
        out.baseColorFactor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                        float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
    out.metallicFactor = float(pbr.metallicFactor);
    out.roughnessFactor = float(pbr.roughnessFactor);
    if (m.emissiveFactor.size() == 3)
        out.emissiveFactor = glm::vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]),
                                       float(m.emissiveFactor[2]));
    out.normalScale = float(m.normalTexture.scale);
    out.occlusionStrength = float(m.occlusionTexture.strength);
    out.alphaMode = toAlphaMode(ctx, where, m.alphaMode);
    out.alphaCutoff = float(m.alphaCutoff);
    out.doubleSided = m.doubleSided;
    out.baseColor = slots.build(pbr.baseColorTexture, where + " baseColorTexture");
    out.metallicRoughness = slots.build(pbr.metallicRoughnessTexture, where + " metallicRoughnessTexture");
    out.normal = slots.build(m.normalTexture, where + " normalTexture");
    out.occlusion = slots.build(m.occlusionTexture, where + " occlusionTexture");
    out.emissive = slots.build(m.emissiveTexture, where + " emissiveTexture");
    readMaterialExtensions(ctx, m, where, slots, out);
    return out;
}

}  // namespace

void convertMaterials(const Context& ctx, Model& model) {
    const tinygltf::Model& doc = ctx.doc;
    model.samplers.reserve(doc.samplers.size());
    for (size_t i = 0; i < doc.samplers.size(); ++i) model.samplers.push_back(toSampler(ctx, doc.samplers[i], i));
    TextureSlotBuilder slots(ctx);
    model.materials.reserve(doc.materials.size());
    for (size_t i = 0; i < doc.materials.size(); ++i)
        model.materials.push_back(toMaterial(ctx, doc.materials[i], i, slots));
    model.images = decodeImages(ctx, slots.usedImages());
}

}  // namespace pbr::gltf
