// lights[] and environment: what lights the scene.
#include <algorithm>

#include "scene/scene_parse_parts.h"

namespace pbr {

namespace {

const std::vector<std::string> kLightKeys = {"type",      "position",  "direction", "color",
                                             "intensity", "r0",        "innerCone", "outerCone",
                                             "enabled",   "shadow"};
const std::vector<std::string> kEnvironmentKeys = {"type", "file", "faces", "color", "rotation",
                                                   "intensity"};

// A key that exists in the format but means nothing for this variant is a mistake worth naming.
void rejectKeys(ObjectReader& r, const std::vector<std::string>& keys, const std::string& variant) {
    for (const std::string& key : keys)
        if (r.get(key.c_str()))
            r.diag.error(r.at(key.c_str()), "'" + key + "' is not used by " + variant +
                                               "; remove it (--set PATH=null removes a key)");
}

LightDesc parseLight(ParseContext& ctx, const json& v, const std::string& ptr) {
    Diagnostics& d = ctx.diag;
    LightDesc l;
    ObjectReader r(d, v, ptr, kLightKeys);
    if (!r.ok) return l;
    std::optional<LightType> type = LightType::Point;
    if (r.get("type")) type.reset();
    r.enumeration("type", type, lightTypeNames(), "light type");
    l.type = type.value_or(LightType::Point);
    const std::string variant = enumName(lightTypeNames(), l.type) + " lights";
    if (type == LightType::Point) rejectKeys(r, {"direction", "innerCone", "outerCone"}, variant);
    if (type == LightType::Directional)
        rejectKeys(r, {"position", "r0", "innerCone", "outerCone"}, variant);
    r.vec3("position", l.position);
    if (const json* dir = r.get("direction")) {
        if (auto v3 = readVec3(d, *dir, r.at("direction"), kAny)) {
            if (glm::length(*v3) < 1e-6f) d.error(r.at("direction"), "direction has zero length");
            else l.direction = *v3;
        }
    }
    r.vec3("color", l.color, kNonNegative);
    r.number("intensity", l.intensity, kNonNegative);
    r.number("r0", l.r0, kPositive);
    r.number("innerCone", l.innerConeDeg, Range{0.0, 90.0, false, true});
    r.number("outerCone", l.outerConeDeg, Range{0.0, 90.0, true, false});
    if (l.innerConeDeg > l.outerConeDeg)
        d.error(r.at(r.get("innerCone") ? "innerCone" : "outerCone"),
                "innerCone must not exceed outerCone (" + std::to_string(l.innerConeDeg) + " > " +
                    std::to_string(l.outerConeDeg) + " degrees)");
    r.boolean("enabled", l.enabled);
    r.boolean("shadow", l.castsShadow);
    return l;
}

std::vector<std::filesystem::path> parseFaces(ParseContext& ctx, const json& v,
                                              const std::string& ptr) {
    Diagnostics& d = ctx.diag;
    std::vector<std::filesystem::path> faces;
    if (v.is_string()) {  // a folder holding px/nx/... or posx/negx/... images
        const auto folder = readPath(d, ctx.roots, v, ptr, PathKind::Directory);
        if (!folder) return faces;
        std::string problem;
        if (auto found = findCubeFaces(*folder, problem)) faces = *found;
        else d.error(ptr, problem);
        return faces;
    }
    if (!v.is_array() || v.size() != 6) {
        d.error(ptr, "expected a folder or an array of 6 image paths (+X -X +Y -Y +Z -Z), got " +
                         (v.is_array() ? std::to_string(v.size()) + " elements" : v.type_name()));
        return faces;
    }
    for (size_t i = 0; i < v.size(); ++i)
        if (auto p = readPath(d, ctx.roots, v[i], childPointer(ptr, i), PathKind::File))
            faces.push_back(*p);
    if (faces.size() != 6) faces.clear();
    return faces;
}

}  // namespace

std::vector<LightDesc> parseLights(ParseContext& ctx, const json& v, const std::string& ptr) {
    std::vector<LightDesc> lights;
    if (!v.is_array()) {
        ctx.diag.error(ptr, std::string("expected an array of lights, got ") + v.type_name());
        return lights;
    }
    for (size_t i = 0; i < v.size(); ++i) lights.push_back(parseLight(ctx, v[i], childPointer(ptr, i)));
    return lights;
}

EnvironmentDesc parseEnvironment(ParseContext& ctx, const json& v, const std::string& ptr) {
    Diagnostics& d = ctx.diag;
    EnvironmentDesc e;
    ObjectReader r(d, v, ptr, kEnvironmentKeys);
    if (!r.ok) return e;
    r.require("type", "(one of " + joinNames(enumNames(environmentKindNames())) + ")");
    std::optional<EnvironmentKind> kind;
    r.enumeration("type", kind, environmentKindNames(), "environment type");
    r.number("rotation", e.rotationDeg);
    r.number("intensity", e.intensity, kNonNegative);
    if (!kind) return e;  // already reported; the other keys depend on it
    e.kind = *kind;
    const std::string variant = enumName(environmentKindNames(), e.kind) + " environments";
    switch (e.kind) {
        case EnvironmentKind::Panorama:
            r.require("file", "(an equirectangular image)");
            rejectKeys(r, {"faces", "color"}, variant);
            if (const json* f = r.get("file"))
                if (auto p = readPath(d, ctx.roots, *f, r.at("file"), PathKind::File)) e.file = *p;
            break;
        case EnvironmentKind::CubeFaces:
            r.require("faces", "(a folder or 6 image paths)");
            rejectKeys(r, {"file", "color"}, variant);
            if (const json* f = r.get("faces")) e.faces = parseFaces(ctx, *f, r.at("faces"));
            break;
        case EnvironmentKind::Uniform:
            rejectKeys(r, {"file", "faces"}, variant);
            r.vec3("color", e.color, kNonNegative);
            break;
        case EnvironmentKind::Studio:
        case EnvironmentKind::Sky:
            rejectKeys(r, {"file", "faces", "color"}, variant);
            break;
    }
    return e;
}

}  // namespace pbr
