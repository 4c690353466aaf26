// models[]: which model, where it stands, and which of its material values are overridden.
#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "assets/builtin_models.h"
#include "assets/model_loader.h"
#include "scene/scene_parse_parts.h"

namespace pbr {

namespace {

const std::vector<std::string> kModelKeys = {"path",      "builtin", "transform", "visible",
                                             "materials", "scene",   "variant",   "parallax"};
const std::vector<std::string> kTransformKeys = {"translation", "rotation", "scale", "matrix"};
constexpr Range kIor{1.0, 1e30};  // KHR_materials_ior also allows 0 (a mirror); scenes ask for ≥ 1

const std::vector<std::string> kMaterialKeys = {
    "name",           "index",           "baseColor",         "metallic",
    "roughness",      "emissive",        "emissiveStrength",  "normalScale",
    "occlusionStrength", "alphaMode",    "alphaCutoff",       "doubleSided",
    "baseColorTexture", "metallicRoughnessTexture", "normalTexture", "occlusionTexture",
    "emissiveTexture", "unlit",          "ior",               "specular",
    "specularColor",  "clearcoat",       "clearcoatRoughness", "sheenColor",
    "sheenRoughness", "anisotropy",      "transmission",      "thickness",
    "attenuationColor", "attenuationDistance", "iridescence", "iridescenceIor",
    "iridescenceThickness", "heightTexture", "heightScale"};

std::optional<glm::quat> parseRotation(Diagnostics& d, const json& v, const std::string& ptr) {
    if (v.is_array()) {
        const auto deg = readVec3(d, v, ptr, kAny);
        if (!deg) return std::nullopt;
        return eulerXyzDegreesToQuat(*deg);
    }
    if (!v.is_object()) {
        d.error(ptr, std::string("expected Euler degrees [x, y, z] or {\"quat\": [x, y, z, w]}, got ") +
                         v.type_name());
        return std::nullopt;
    }
    ObjectReader r(d, v, ptr, {"quat"});
    r.require("quat");
    const json* q = r.get("quat");
    if (!q) return std::nullopt;
    const auto xs = readNumbers(d, *q, r.at("quat"), 4, 4, kAny);
    if (!xs) return std::nullopt;
    const glm::quat quat((*xs)[3], (*xs)[0], (*xs)[1], (*xs)[2]);  // glm takes w first
    const float length = glm::length(quat);
    if (length < 1e-6f) {
        d.error(r.at("quat"), "quaternion has zero length");
        return std::nullopt;
    }
    // Leave (near-)unit input bit-exact so a dumped scene reads back unchanged.
    return std::abs(length - 1.0f) > 1e-6f ? quat / length : quat;
}

std::optional<glm::vec3> parseScale(Diagnostics& d, const json& v, const std::string& ptr) {
    std::optional<glm::vec3> s;
    if (v.is_number()) {
        if (auto x = readNumber(d, v, ptr, kAny)) s = glm::vec3(*x);
    } else if (v.is_array()) {
        s = readVec3(d, v, ptr, kAny);
    } else {
        d.error(ptr, std::string("expected a number or [x, y, z], got ") + v.type_name());
    }
    if (s && (s->x == 0.0f || s->y == 0.0f || s->z == 0.0f)) {
        d.error(ptr, "scale must not be zero (negative values mirror)");
        return std::nullopt;
    }
    return s;
}

std::string lowerCase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

void parseMaterialFields(ParseContext& ctx, ObjectReader& r, MaterialOverride& m) {
    Diagnostics& d = ctx.diag;
    if (const json* v = r.get("baseColor"))
        if (auto c = readColor(d, *v, r.at("baseColor"), true, kUnit)) m.baseColorFactor = *c;
    r.number("metallic", m.metallicFactor, kUnit);
    r.number("roughness", m.roughnessFactor, kUnit);
    r.vec3("emissive", m.emissiveFactor, kUnit);
    r.number("emissiveStrength", m.emissiveStrength, kNonNegative);
    r.number("normalScale", m.normalScale, kAny);
    r.number("occlusionStrength", m.occlusionStrength, kUnit);
    r.number("alphaCutoff", m.alphaCutoff, kNonNegative);
    r.boolean("doubleSided", m.doubleSided);
    r.boolean("unlit", m.unlit);
    r.number("ior", m.ior, kIor);
    r.number("specular", m.specularFactor, kUnit);
    r.vec3("specularColor", m.specularColorFactor, kNonNegative);
    r.number("clearcoat", m.clearcoatFactor, kUnit);
    r.number("clearcoatRoughness", m.clearcoatRoughnessFactor, kUnit);
    r.vec3("sheenColor", m.sheenColorFactor, kUnit);
    r.number("sheenRoughness", m.sheenRoughnessFactor, kUnit);
    r.number("anisotropy", m.anisotropyStrength, kUnit);
    r.number("transmission", m.transmissionFactor, kUnit);
    r.number("thickness", m.thicknessFactor, kNonNegative);
    r.vec3("attenuationColor", m.attenuationColor, kUnit);
    r.number("attenuationDistance", m.attenuationDistance, kPositive);
    r.number("iridescence", m.iridescenceFactor, kUnit);
    r.number("iridescenceIor", m.iridescenceIor, kIor);
    if (const json* v = r.get("iridescenceThickness"))  // [minimum, maximum] nm; either may be larger
        if (auto t = readNumbers(d, *v, r.at("iridescenceThickness"), 2, 2, kNonNegative))
            m.iridescenceThickness = glm::vec2((*t)[0], (*t)[1]);
    r.number("heightScale", m.heightScale, kNonNegative);
    if (const json* v = r.get("alphaMode")) {
        // glTF spells these in capitals; accept either spelling.
        json lowered = v->is_string() ? json(lowerCase(v->get<std::string>())) : *v;
        if (auto a = readEnum(d, lowered, r.at("alphaMode"), alphaModeNames(), "alpha mode"))
            m.alphaMode = *a;
    }
    for (const auto& [key, slot] : MaterialOverride::textureOverrides(m))
        if (const json* v = r.get(key))
            if (auto p = readPath(d, ctx.roots, *v, r.at(key), PathKind::File)) *slot = *p;
}

std::vector<MaterialOverride> parseMaterials(ParseContext& ctx, const json& v,
                                             const std::string& ptr) {
    std::vector<MaterialOverride> out;
    Diagnostics& d = ctx.diag;
    if (v.is_object()) {  // {"MaterialName": {...}}
        std::vector<std::string> keys = kMaterialKeys;
        keys.erase(keys.begin(), keys.begin() + 2);  // the key already names it
        for (const auto& [name, body] : v.items()) {
            const std::string at = childPointer(ptr, name);
            ObjectReader r(d, body, at, keys);
            MaterialOverride m;
            m.name = name;
            m.where = d.where(at);
            parseMaterialFields(ctx, r, m);
            out.push_back(std::move(m));
        }
    } else if (v.is_array()) {  // [{"name": ...} or {"index": ...}]
        for (size_t i = 0; i < v.size(); ++i) {
            const std::string at = childPointer(ptr, i);
            ObjectReader r(d, v[i], at, kMaterialKeys);
            if (!r.ok) continue;
            MaterialOverride m;
            m.where = d.where(at);
            if (const json* n = r.get("name")) m.name = readString(d, *n, r.at("name"));
            r.integer("index", m.index, 0, 1 << 20);
            if (r.get("name") && r.get("index"))
                d.error(at, "give 'name' or 'index', not both");
            else if (!r.get("name") && !r.get("index"))
                d.error(at, "missing 'name' or 'index' naming the material to override");
            parseMaterialFields(ctx, r, m);
            out.push_back(std::move(m));
        }
    } else {
        d.error(ptr, std::string("expected an object keyed by material name or an array of "
                                 "{\"name\"|\"index\": ...} entries, got ") + v.type_name());
    }
    return out;
}

// "scene": an index (integer >= 0) or a name (non-empty string) of one of the glTF file's scenes;
// whether the file has it is checked when the file is loaded.
void parseGltfScene(Diagnostics& d, const json& v, const std::string& ptr, bool builtin, ModelDesc& m) {
    if (v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0)) {
        m.gltfSceneIndex = v.get<size_t>();
    } else if (v.is_string() && !v.get<std::string>().empty()) {
        m.gltfSceneName = v.get<std::string>();
    } else {
        d.error(ptr, std::string("expected a glTF scene index (an integer >= 0) or name (a non-empty string), got ") +
                         (v.is_string() ? "an empty string" : v.dump()));
        return;
    }
    if (builtin) d.error(ptr, "'scene' picks one of a glTF file's scenes; built-in models have none");
}

ModelDesc parseModel(ParseContext& ctx, const json& v, const std::string& ptr) {
    Diagnostics& d = ctx.diag;
    ModelDesc m;
    ObjectReader r(d, v, ptr, kModelKeys);
    if (!r.ok) return m;
    const json* path = r.get("path");
    const json* builtin = r.get("builtin");
    if (path && builtin) d.error(ptr, "give 'path' or 'builtin', not both");
    if (!path && !builtin)
        d.error(ptr, "missing 'path' (a glTF file) or 'builtin' (one of " +
                         joinNames(builtinModelNames()) + ")");
    if (path)
        if (auto p = readPath(d, ctx.roots, *path, r.at("path"), PathKind::File)) {
            m.path = *p;
            if (!modelFormatFor(m.path)) d.error(r.at("path"), unsupportedModelFormatProblem(m.path));
        }
    if (builtin) {
        if (auto name = readString(d, *builtin, r.at("builtin"))) {
            const auto names = builtinModelNames();
            if (std::find(names.begin(), names.end(), *name) == names.end())
                d.error(r.at("builtin"), unknownNameMessage("builtin model", *name, names));
            else m.builtin = *name;
        }
    }
    if (const json* scene = r.get("scene")) parseGltfScene(d, *scene, r.at("scene"), builtin != nullptr, m);
    if (const json* variant = r.get("variant")) {
        // Whether the file has it is checked when the file is loaded.
        if (auto name = readString(d, *variant, r.at("variant"))) {
            if (name->empty()) d.error(r.at("variant"), "expected a material variant name, got an empty string");
            else if (builtin) d.error(r.at("variant"), "'variant' picks a glTF file's KHR_materials_variants; built-in models have none");
            else m.variant = *name;
        }
    }
    // 'scene' and 'variant' choose among what a glTF file holds; the other formats have neither.
    if (const auto format = m.path.empty() ? std::nullopt : modelFormatFor(m.path); format && *format != ModelFormat::Gltf)
        for (const char* key : {"scene", "variant"})
            if (r.get(key))
                d.error(r.at(key), std::string("'") + key + "' picks one of a glTF file's " +
                                       (key[0] == 's' ? "scenes" : "KHR_materials_variants") + "; " +
                                       m.path.filename().string() + " is " + modelFormatName(*format) + ", not glTF");
    if (const json* t = r.get("transform")) m.transform = parseTransform(ctx, *t, r.at("transform"));
    r.boolean("visible", m.visible);
    r.boolean("parallax", m.parallax);
    if (const json* mats = r.get("materials")) m.materials = parseMaterials(ctx, *mats, r.at("materials"));
    return m;
}

}  // namespace

glm::quat eulerXyzDegreesToQuat(const glm::vec3& degrees) {
    const glm::vec3 rad = glm::radians(degrees);
    return glm::angleAxis(rad.z, glm::vec3(0, 0, 1)) * glm::angleAxis(rad.y, glm::vec3(0, 1, 0)) *
           glm::angleAxis(rad.x, glm::vec3(1, 0, 0));
}

Transform parseTransform(ParseContext& ctx, const json& v, const std::string& ptr) {
    Diagnostics& d = ctx.diag;
    Transform t;
    ObjectReader r(d, v, ptr, kTransformKeys);
    if (!r.ok) return t;
    if (const json* m = r.get("matrix")) {
        if (r.get("translation") || r.get("rotation") || r.get("scale"))
            d.error(r.at("matrix"), "'matrix' replaces translation/rotation/scale; give one or the other");
        if (auto xs = readNumbers(d, *m, r.at("matrix"), 16, 16, kAny)) {
            const glm::mat4 matrix = glm::make_mat4(xs->data());  // both column-major
            // A singular matrix (all zeros, a zero column) flattens the model to nothing and
            // breaks its normals; scale 0 is refused the same way.
            const float det = glm::determinant(glm::mat3(matrix));
            if (!std::isfinite(det) || std::abs(det) < 1e-12f)
                d.error(r.at("matrix"), "matrix is singular (determinant of its 3x3 part is " +
                                            std::to_string(det) + "): it would flatten the model");
            else t.matrix = matrix;
        }
        return t;
    }
    r.vec3("translation", t.translation);
    if (const json* rot = r.get("rotation"))
        if (auto q = parseRotation(d, *rot, r.at("rotation"))) t.rotation = *q;
    if (const json* s = r.get("scale"))
        if (auto sc = parseScale(d, *s, r.at("scale"))) t.scale = *sc;
    return t;
}

std::vector<ModelDesc> parseModels(ParseContext& ctx, const json& v, const std::string& ptr) {
    std::vector<ModelDesc> models;
    if (!v.is_array()) {
        ctx.diag.error(ptr, std::string("expected an array of models, got ") + v.type_name());
        return models;
    }
    for (size_t i = 0; i < v.size(); ++i) models.push_back(parseModel(ctx, v[i], childPointer(ptr, i)));
    return models;
}

}  // namespace pbr
