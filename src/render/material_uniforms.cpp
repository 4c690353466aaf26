#include "render/material_uniforms.h"

#include <cmath>

namespace pbr {
namespace {

static_assert(sizeof(shader::MaterialUniforms) == (17 + 2 * shader::kTextureSlotCount) * 16,
              "std140 layout of MaterialUniforms");

void writeTransform(shader::MaterialUniforms& u, int slot, const TextureSlot& tex) {
    const glm::mat3 m = tex.transform.matrix();
    u.uvTransform[slot * 2] = glm::vec4(m[0][0], m[1][0], m[2][0], 0.0f);
    u.uvTransform[slot * 2 + 1] = glm::vec4(m[0][1], m[1][1], m[2][1], 0.0f);
}

}  // namespace

std::array<MaterialTexture, shader::kTextureSlotCount> materialTextures(const Material& m) {
    using enum TexelEncoding;
    return {{{&m.baseColor, Srgb},
             {&m.metallicRoughness, Linear},
             {&m.normal, UnitVector},
             {&m.occlusion, Linear},
             {&m.emissive, Srgb},
             {&m.clearcoat.texture, Linear},
             {&m.clearcoat.roughnessTexture, Linear},
             {&m.clearcoat.normalTexture, UnitVector},
             {&m.sheen.colorTexture, Srgb},
             {&m.sheen.roughnessTexture, Linear},
             {&m.specular.texture, Linear},
             {&m.specular.colorTexture, Srgb},
             {&m.anisotropy.texture, Linear},
             {&m.transmission.texture, Linear},
             {&m.volume.thicknessTexture, Linear},
             {&m.iridescence.texture, Linear},
             {&m.iridescence.thicknessTexture, Linear},
             {&m.height.texture, Linear}}};
}

int materialFeatures(const Material& m, Topology topology) {
    if (m.unlit) return 0;
    const bool transmissive = m.transmissive() && topology == Topology::Triangles;
    return (transmissive ? shader::kMaterialFeatureTransmission : 0) |
           (m.iridescence.factor > 0.0f ? shader::kMaterialFeatureIridescence : 0) |
           (m.height.texture.present() && m.height.scale > 0.0f ? shader::kMaterialFeatureParallax : 0);
}

shader::MaterialUniforms materialUniforms(const Material& m, bool hasTangents, bool lit) {
    shader::MaterialUniforms u{};
    u.baseColorFactor = m.baseColorFactor;
    u.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
    u.params = {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength};
    const int mode = m.alphaMode == AlphaMode::Mask ? shader::kAlphaMask
                     : m.alphaMode == AlphaMode::Blend ? shader::kAlphaBlend : shader::kAlphaOpaque;
    u.alpha = {m.alphaCutoff, float(mode), m.doubleSided ? 1.0f : 0.0f, m.clearcoat.normalScale};
    u.specular = glm::vec4(m.specular.colorFactor, m.specular.factor);
    u.layers = {m.ior,
                !lit      ? 2.0f
                : m.unlit ? 1.0f
                          : 0.0f,
                m.clearcoat.factor, m.clearcoat.roughnessFactor};
    u.sheen = glm::vec4(m.sheen.colorFactor, m.sheen.roughnessFactor);
    const auto textures = materialTextures(m);
    int mask = 0;
    std::array<int, shader::kTextureSlotCount> sets{};
    for (int i = 0; i < shader::kTextureSlotCount; ++i) {
        if (textures[size_t(i)].slot->present()) mask |= 1 << i;
        sets[size_t(i)] = textures[size_t(i)].slot->texCoord;
        writeTransform(u, i, *textures[size_t(i)].slot);
    }
    u.texCoordA = {sets[0], sets[1], sets[2], sets[3]};
    u.texCoordB = {sets[4], mask, hasTangents ? 1 : 0, 0};
    u.texCoordC = {sets[5], sets[6], sets[7], sets[8]};
    u.texCoordD = {sets[9], sets[10], sets[11], sets[12]};
    u.anisotropy = {m.anisotropy.strength, std::cos(m.anisotropy.rotation), std::sin(m.anisotropy.rotation), 0.0f};
    u.texCoordE = {sets[13], sets[14], sets[15], sets[16]};
    const float distance = m.volume.attenuationDistance;
    u.transmission = {m.transmission.factor, m.volume.thicknessFactor, std::isfinite(distance) ? 1.0f / distance : 0.0f,
                      0.0f};
    u.attenuation = glm::vec4(m.volume.attenuationColor, 0.0f);
    u.iridescence = {m.iridescence.factor, m.iridescence.ior, m.iridescence.thicknessMinimum,
                     m.iridescence.thicknessMaximum};
    // Without a tangent frame the shader has no tangent space to march in (readSurface skips it).
    u.parallax = {m.height.texture.present() ? m.height.scale : 0.0f,
                  float(m.height.texture.texCoord), 0.0f, 0.0f};
    return u;
}

}  // namespace pbr
