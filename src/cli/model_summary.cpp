#include "cli/model_summary.h"

#include <cmath>

namespace pbr::cli {
namespace {

// The KHR_materials_* layers a material uses (the ones pbrender renders).
nlohmann::json materialLayers(const Material& m) {
    nlohmann::json layers = nlohmann::json::array();
    if (m.unlit) layers.push_back("unlit");
    if (m.clearcoat.factor > 0.0f) layers.push_back("clearcoat");
    if (m.sheen.colorFactor != glm::vec3(0.0f)) layers.push_back("sheen");
    if (m.anisotropy.strength > 0.0f || m.anisotropy.texture.present()) layers.push_back("anisotropy");
    if (m.transmissive()) layers.push_back("transmission");
    if (m.volume.thicknessFactor > 0.0f || std::isfinite(m.volume.attenuationDistance)) layers.push_back("volume");
    if (m.iridescence.factor > 0.0f) layers.push_back("iridescence");
    if (m.specular.factor != 1.0f || m.specular.colorFactor != glm::vec3(1.0f) || m.specular.texture.present() ||
        m.specular.colorTexture.present())
        layers.push_back("specular");
    if (m.ior != 1.5f) layers.push_back("ior");
    if (m.emissiveStrength != 1.0f) layers.push_back("emissive_strength");
    return layers;
}

std::string joined(const nlohmann::json& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
    return out;
}

}  // namespace

nlohmann::json modelSummary(const Model& model) {
    nlohmann::json s;
    s["file"] = model.source.string();
    size_t primitives = 0;
    for (const Mesh& mesh : model.meshes) primitives += mesh.primitives.size();
    s["meshes"] = model.meshes.size();
    s["primitives"] = primitives;
    s["instances"] = model.instances.size();
    s["triangles"] = model.triangleCount();
    s["materials"] = nlohmann::json::array();
    for (size_t i = 0; i < model.materials.size(); ++i)
        s["materials"].push_back({{"index", i}, {"name", model.materials[i].name},
                                  {"layers", materialLayers(model.materials[i])}});
    s["variants"] = model.variants;
    s["animations"] = nlohmann::json::array();
    for (const Animation& a : model.animations)
        s["animations"].push_back({{"name", a.name}, {"duration", a.duration}});
    s["cameras"] = model.cameras.size();
    s["lights"] = model.lights.size();
    s["images"] = model.images.size();
    s["warnings"] = model.warnings;
    return s;
}

std::string modelSummaryText(const nlohmann::json& s) {
    std::string out = s["file"].get<std::string>() + "\n";
    out += "  geometry    " + std::to_string(s["meshes"].get<size_t>()) + " meshes, " +
           std::to_string(s["primitives"].get<size_t>()) + " primitives, " +
           std::to_string(s["instances"].get<size_t>()) + " instances, " +
           std::to_string(s["triangles"].get<size_t>()) + " triangles\n";
    out += "  materials   " + std::to_string(s["materials"].size()) + "\n";
    for (const auto& m : s["materials"]) {
        out += "    " + std::to_string(m["index"].get<size_t>()) + ": '" + m["name"].get<std::string>() + "'";
        if (!m["layers"].empty()) out += " (" + joined(m["layers"]) + ")";
        out += "\n";
    }
    out += "  variants    " + (s["variants"].empty() ? std::string("none") : joined(s["variants"])) + "\n";
    out += "  animations  " + std::to_string(s["animations"].size());
    for (const auto& a : s["animations"]) out += (&a == &s["animations"][0] ? ": '" : ", '") + a["name"].get<std::string>() + "'";
    out += "\n  cameras     " + std::to_string(s["cameras"].get<size_t>()) + ", lights " +
           std::to_string(s["lights"].get<size_t>()) + ", images " + std::to_string(s["images"].get<size_t>()) + "\n";
    for (const auto& w : s["warnings"]) out += "  warning: " + w.get<std::string>() + "\n";
    return out;
}

}  // namespace pbr::cli
