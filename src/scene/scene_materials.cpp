// Applying a scene file's material overrides to a loaded model.
#include "assets/image_file.h"
#include "scene/scene_diagnostics.h"
#include "scene/scene_json.h"

namespace pbr {

namespace {

std::string materialList(const Model& model) {
    if (model.materials.empty()) return "(the model has no materials)";
    std::string out;
    for (size_t i = 0; i < model.materials.size(); ++i)
        out += (i ? ", " : "") + std::to_string(i) + ": '" + model.materials[i].name + "'";
    return out;
}

std::string modelName(const Model& model) {
    return model.source.empty() ? std::string("the model") : model.source.filename().string();
}

int findMaterial(const Model& model, const MaterialOverride& o, const std::string& where) {
    if (o.index) {
        if (*o.index < 0 || size_t(*o.index) >= model.materials.size())
            throw InputError(where, "material index " + std::to_string(*o.index) + " out of range in " +
                                        modelName(model) + "; available: " + materialList(model));
        return *o.index;
    }
    PBR_CHECK(o.name.has_value(), "material override without name or index at " + where);
    std::vector<std::string> names;
    for (size_t i = 0; i < model.materials.size(); ++i) {
        if (model.materials[i].name == *o.name) return int(i);
        names.push_back(model.materials[i].name);
    }
    std::string msg = "no material named '" + *o.name + "' in " + modelName(model);
    const std::string hint = unknownNameMessage("material", *o.name, names);
    const size_t mean = hint.find(" (did you mean");
    if (mean != std::string::npos) msg += hint.substr(mean);
    throw InputError(where, msg + "; available: " + materialList(model));
}

void replaceTexture(Model& model, TextureSlot& slot, const std::filesystem::path& file) {
    model.images.push_back(loadImageFile(file));
    slot.image = int(model.images.size()) - 1;  // sampler, UV set and transform stay the file's
}

// glTF has no height map, so its slot takes the sampling of the texture it displaces: the normal
// map's (sampler, UV set, transform), else the base colour's, else UV set 0 untransformed.
void addHeightTexture(Model& model, Material& m, const std::filesystem::path& file) {
    const TextureSlot& like = m.normal.present()      ? m.normal
                              : m.baseColor.present() ? m.baseColor
                                                      : TextureSlot{};
    m.height.texture = like;
    replaceTexture(model, m.height.texture, file);
}

}  // namespace

namespace {

void applyFactors(Material& m, const MaterialOverride& o) {
    if (o.baseColorFactor) m.baseColorFactor = *o.baseColorFactor;
    if (o.metallicFactor) m.metallicFactor = *o.metallicFactor;
    if (o.roughnessFactor) m.roughnessFactor = *o.roughnessFactor;
    if (o.emissiveFactor) m.emissiveFactor = *o.emissiveFactor;
    if (o.emissiveStrength) m.emissiveStrength = *o.emissiveStrength;
    if (o.normalScale) m.normalScale = *o.normalScale;
    if (o.occlusionStrength) m.occlusionStrength = *o.occlusionStrength;
    if (o.alphaMode) m.alphaMode = *o.alphaMode;
    if (o.alphaCutoff) m.alphaCutoff = *o.alphaCutoff;
    if (o.doubleSided) m.doubleSided = *o.doubleSided;
    if (o.unlit) m.unlit = *o.unlit;
    if (o.ior) m.ior = *o.ior;
    if (o.specularFactor) m.specular.factor = *o.specularFactor;
    if (o.specularColorFactor) m.specular.colorFactor = *o.specularColorFactor;
    if (o.clearcoatFactor) m.clearcoat.factor = *o.clearcoatFactor;
    if (o.clearcoatRoughnessFactor) m.clearcoat.roughnessFactor = *o.clearcoatRoughnessFactor;
    if (o.sheenColorFactor) m.sheen.colorFactor = *o.sheenColorFactor;
    if (o.sheenRoughnessFactor) m.sheen.roughnessFactor = *o.sheenRoughnessFactor;
    if (o.anisotropyStrength) m.anisotropy.strength = *o.anisotropyStrength;
    if (o.transmissionFactor) m.transmission.factor = *o.transmissionFactor;
    if (o.thicknessFactor) m.volume.thicknessFactor = *o.thicknessFactor;
    if (o.attenuationColor) m.volume.attenuationColor = *o.attenuationColor;
    if (o.attenuationDistance) m.volume.attenuationDistance = *o.attenuationDistance;
    if (o.iridescenceFactor) m.iridescence.factor = *o.iridescenceFactor;
    if (o.iridescenceIor) m.iridescence.ior = *o.iridescenceIor;
    if (o.iridescenceThickness) {
        m.iridescence.thicknessMinimum = o.iridescenceThickness->x;
        m.iridescence.thicknessMaximum = o.iridescenceThickness->y;
    }
    if (o.heightScale) m.height.scale = *o.heightScale;
}

// The materials an override addresses: one by name or index, or all of them for the name "*".
std::vector<size_t> targets(const Model& model, const MaterialOverride& o, const std::string& where) {
    if (o.name && *o.name == kAllMaterials && !o.index) {
        std::vector<size_t> all(model.materials.size());
        for (size_t i = 0; i < all.size(); ++i) all[i] = i;
        return all;
    }
    return {size_t(findMaterial(model, o, where))};
}

}  // namespace

void applyMaterialOverrides(Model& model, const std::vector<MaterialOverride>& overrides,
                            const std::filesystem::path& sceneFile) {
    for (const MaterialOverride& o : overrides) {
        const std::string where = o.where.empty() ? displayName(sceneFile) : o.where;
        for (size_t index : targets(model, o, where)) {
            Material& m = model.materials[index];
            applyFactors(m, o);
            if (o.baseColorTexture) replaceTexture(model, m.baseColor, *o.baseColorTexture);
            if (o.metallicRoughnessTexture) replaceTexture(model, m.metallicRoughness, *o.metallicRoughnessTexture);
            if (o.normalTexture) replaceTexture(model, m.normal, *o.normalTexture);
            if (o.occlusionTexture) replaceTexture(model, m.occlusion, *o.occlusionTexture);
            if (o.emissiveTexture) replaceTexture(model, m.emissive, *o.emissiveTexture);
            if (o.heightTexture) addHeightTexture(model, m, *o.heightTexture);
        }
    }
}

void applyMaterialFactors(Model& model, const std::vector<MaterialOverride>& overrides,
                          const std::filesystem::path& sceneFile) {
    for (const MaterialOverride& o : overrides) {
        const std::string where = o.where.empty() ? displayName(sceneFile) : o.where;
        for (size_t index : targets(model, o, where)) applyFactors(model.materials[index], o);
    }
}

}  // namespace pbr
