#include "assets/gltf_material_extensions.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace pbr::gltf {
namespace {

constexpr float kNoLimit = std::numeric_limits<float>::infinity();

std::string shortNumber(double x) {
    if (x == kNoLimit) return "inf";
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

// One extension object of one material: typed reads with the schema's ranges.
struct ExtensionReader {
    const Context& ctx;
    const tinygltf::Value& object;
    std::string where;  // `materials[0] "paint": KHR_materials_clearcoat`

    [[noreturn]] void reject(const std::string& key, const std::string& what) const {
        fail(ctx, where, key + " " + what);
    }

    float number(const char* key, float fallback, float lo, float hi) const {
        if (!object.Has(key)) return fallback;
        const tinygltf::Value& v = object.Get(key);
        if (!v.IsNumber()) reject(key, "must be a number");
        const double x = v.GetNumberAsDouble();
        if (!std::isfinite(x) || x < lo || x > hi)
            reject(key, "is " + shortNumber(x) + "; expected a number in [" + shortNumber(lo) + ", " + shortNumber(hi) + "]");
        return float(x);
    }

    glm::vec3 color(const char* key, glm::vec3 fallback, float hi) const {
        if (!object.Has(key)) return fallback;
        const tinygltf::Value& v = object.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 3) reject(key, "must be an array of 3 numbers");
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) {
            const tinygltf::Value& x = v.Get(i);
            if (!x.IsNumber() || !std::isfinite(x.GetNumberAsDouble()) || x.GetNumberAsDouble() < 0.0 ||
                x.GetNumberAsDouble() > hi)
                reject(key, "must hold 3 numbers in [0, " + shortNumber(hi) + "]");
            c[i] = float(x.GetNumberAsDouble());
        }
        return c;
    }

    TextureSlot texture(TextureSlotBuilder& slots, const char* key) const {
        if (!object.Has(key)) return {};
        if (!object.Get(key).IsObject()) reject(key, "must be a textureInfo object");
        return slots.build(object.Get(key), where + " " + key);
    }
};

void readUnlit(Material& out) { out.unlit = true; }

void readIor(const ExtensionReader& r, Material& out) {
    // The schema allows 0 (a perfect mirror: F0 = 1) or an IOR of at least 1.
    out.ior = r.number("ior", 1.5f, 0.0f, kNoLimit);
    if (out.ior > 0.0f && out.ior < 1.0f) r.reject("ior", "is " + shortNumber(out.ior) + "; expected 0 or at least 1");
}

void readSpecular(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.specular.factor = r.number("specularFactor", 1.0f, 0.0f, 1.0f);
    out.specular.texture = r.texture(slots, "specularTexture");
    out.specular.colorFactor = r.color("specularColorFactor", glm::vec3(1.0f), kNoLimit);
    out.specular.colorTexture = r.texture(slots, "specularColorTexture");
}

void readClearcoat(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.clearcoat.factor = r.number("clearcoatFactor", 0.0f, 0.0f, 1.0f);
    out.clearcoat.texture = r.texture(slots, "clearcoatTexture");
    out.clearcoat.roughnessFactor = r.number("clearcoatRoughnessFactor", 0.0f, 0.0f, 1.0f);
    out.clearcoat.roughnessTexture = r.texture(slots, "clearcoatRoughnessTexture");
    out.clearcoat.normalTexture = r.texture(slots, "clearcoatNormalTexture");
    if (r.object.Has("clearcoatNormalTexture")) {
        const tinygltf::Value& normal = r.object.Get("clearcoatNormalTexture");
        if (normal.Has("scale") && !normal.Get("scale").IsNumber())
            r.reject("clearcoatNormalTexture.scale", "must be a number");
        out.clearcoat.normalScale = float(numberOr(normal, "scale", 1.0));
    }
}

void readSheen(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.sheen.colorFactor = r.color("sheenColorFactor", glm::vec3(0.0f), 1.0f);
    out.sheen.colorTexture = r.texture(slots, "sheenColorTexture");
    out.sheen.roughnessFactor = r.number("sheenRoughnessFactor", 0.0f, 0.0f, 1.0f);
    out.sheen.roughnessTexture = r.texture(slots, "sheenRoughnessTexture");
}

void readAnisotropy(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.anisotropy.strength = r.number("anisotropyStrength", 0.0f, 0.0f, 1.0f);
    out.anisotropy.rotation = r.number("anisotropyRotation", 0.0f, -kNoLimit, kNoLimit);
    out.anisotropy.texture = r.texture(slots, "anisotropyTexture");
}

void readTransmission(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.transmission.factor = r.number("transmissionFactor", 0.0f, 0.0f, 1.0f);
    out.transmission.texture = r.texture(slots, "transmissionTexture");
}

void readVolume(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.volume.thicknessFactor = r.number("thicknessFactor", 0.0f, 0.0f, kNoLimit);
    out.volume.thicknessTexture = r.texture(slots, "thicknessTexture");
    // The schema's exclusiveMinimum 0: a zero distance would absorb everything at once.
    out.volume.attenuationDistance = r.number("attenuationDistance", kNoLimit, 0.0f, kNoLimit);
    if (out.volume.attenuationDistance == 0.0f) r.reject("attenuationDistance", "is 0; expected a number > 0");
    out.volume.attenuationColor = r.color("attenuationColor", glm::vec3(1.0f), 1.0f);
}

void readIridescence(const ExtensionReader& r, TextureSlotBuilder& slots, Material& out) {
    out.iridescence.factor = r.number("iridescenceFactor", 0.0f, 0.0f, 1.0f);
    out.iridescence.texture = r.texture(slots, "iridescenceTexture");
    out.iridescence.ior = r.number("iridescenceIor", 1.3f, 1.0f, kNoLimit);
    // Thicknesses in nm; the minimum may exceed the maximum (the texture then runs backwards).
    out.iridescence.thicknessMinimum =
        r.number("iridescenceThicknessMinimum", 100.0f, 0.0f, kNoLimit);
    out.iridescence.thicknessMaximum =
        r.number("iridescenceThicknessMaximum", 400.0f, 0.0f, kNoLimit);
    out.iridescence.thicknessTexture = r.texture(slots, "iridescenceThicknessTexture");
}

}  // namespace

void readMaterialExtensions(const Context& ctx, const tinygltf::Material& m, const std::string& where,
                            TextureSlotBuilder& slots, Material& out) {
    for (const auto& [name, value] : m.extensions) {
        if (!value.IsObject()) fail(ctx, where, name + " must be an object");
        const ExtensionReader r{ctx, value, where + ": " + name};
        if (name == "KHR_materials_emissive_strength")
            out.emissiveStrength = r.number("emissiveStrength", 1.0f, 0.0f, kNoLimit);
        else if (name == "KHR_materials_unlit") readUnlit(out);
        else if (name == "KHR_materials_ior") readIor(r, out);
        else if (name == "KHR_materials_specular") readSpecular(r, slots, out);
        else if (name == "KHR_materials_clearcoat") readClearcoat(r, slots, out);
        else if (name == "KHR_materials_sheen") readSheen(r, slots, out);
        else if (name == "KHR_materials_anisotropy") readAnisotropy(r, slots, out);
        else if (name == "KHR_materials_transmission") readTransmission(r, slots, out);
        else if (name == "KHR_materials_volume") readVolume(r, slots, out);
        else if (name == "KHR_materials_iridescence") readIridescence(r, slots, out);
    }
}

}  // namespace pbr::gltf
