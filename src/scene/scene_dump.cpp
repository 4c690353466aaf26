// Scene → JSON with every value written out: what `--dump-scene` shows and what --set edits for
// the built-in scene. Only keys valid for each variant are written, so the result parses back.
#include <charconv>
#include <cstdlib>

#include "scene/scene_enums.h"
#include "scene/scene_json.h"

namespace pbr {

namespace {

using nlohmann::json;

// The shortest decimal that reads back as the same float: 0.04 rather than 0.03999999910593033.
json num(float f) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
    const double d = std::strtod(std::string(buf, end).c_str(), nullptr);
    return float(d) == f ? d : double(f);
}
json vec(const glm::vec3& v) { return json::array({num(v.x), num(v.y), num(v.z)}); }
json vec(const glm::vec4& v) { return json::array({num(v.x), num(v.y), num(v.z), num(v.w)}); }

json transformToJson(const Transform& t) {
    if (t.matrix) {
        json m = json::array();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m.push_back(num((*t.matrix)[c][r]));  // column-major
        return {{"matrix", m}};
    }
    const glm::quat& q = t.rotation;
    return {{"translation", vec(t.translation)},
            {"rotation", {{"quat", json::array({num(q.x), num(q.y), num(q.z), num(q.w)})}}},
            {"scale", vec(t.scale)}};
}

json materialFields(const MaterialOverride& m) {
    json j = json::object();
    if (m.baseColorFactor) j["baseColor"] = vec(*m.baseColorFactor);
    if (m.metallicFactor) j["metallic"] = num(*m.metallicFactor);
    if (m.roughnessFactor) j["roughness"] = num(*m.roughnessFactor);
    if (m.emissiveFactor) j["emissive"] = vec(*m.emissiveFactor);
    if (m.emissiveStrength) j["emissiveStrength"] = num(*m.emissiveStrength);
    if (m.normalScale) j["normalScale"] = num(*m.normalScale);
    if (m.occlusionStrength) j["occlusionStrength"] = num(*m.occlusionStrength);
    if (m.alphaMode) j["alphaMode"] = enumName(alphaModeNames(), *m.alphaMode);
    if (m.alphaCutoff) j["alphaCutoff"] = num(*m.alphaCutoff);
    if (m.doubleSided) j["doubleSided"] = *m.doubleSided;
    if (m.unlit) j["unlit"] = *m.unlit;
    if (m.ior) j["ior"] = num(*m.ior);
    if (m.specularFactor) j["specular"] = num(*m.specularFactor);
    if (m.specularColorFactor) j["specularColor"] = vec(*m.specularColorFactor);
    if (m.clearcoatFactor) j["clearcoat"] = num(*m.clearcoatFactor);
    if (m.clearcoatRoughnessFactor) j["clearcoatRoughness"] = num(*m.clearcoatRoughnessFactor);
    if (m.sheenColorFactor) j["sheenColor"] = vec(*m.sheenColorFactor);
    if (m.sheenRoughnessFactor) j["sheenRoughness"] = num(*m.sheenRoughnessFactor);
    if (m.anisotropyStrength) j["anisotropy"] = num(*m.anisotropyStrength);
    if (m.transmissionFactor) j["transmission"] = num(*m.transmissionFactor);
    if (m.thicknessFactor) j["thickness"] = num(*m.thicknessFactor);
    if (m.attenuationColor) j["attenuationColor"] = vec(*m.attenuationColor);
    if (m.attenuationDistance) j["attenuationDistance"] = num(*m.attenuationDistance);
    if (m.iridescenceFactor) j["iridescence"] = num(*m.iridescenceFactor);
    if (m.iridescenceIor) j["iridescenceIor"] = num(*m.iridescenceIor);
    if (m.iridescenceThickness)
        j["iridescenceThickness"] =
            json::array({num(m.iridescenceThickness->x), num(m.iridescenceThickness->y)});
    if (m.heightScale) j["heightScale"] = num(*m.heightScale);
    for (const auto& [key, slot] : MaterialOverride::textureOverrides(m))
        if (*slot) j[key] = slot->value().string();
    return j;
}

json materialsToJson(const std::vector<MaterialOverride>& overrides) {
    bool allNamed = true;
    for (const MaterialOverride& m : overrides) allNamed = allNamed && m.name && !m.index;
    if (allNamed) {  // the hand-written form: keyed by name
        json j = json::object();
        for (const MaterialOverride& m : overrides) j[*m.name] = materialFields(m);
        if (j.size() == overrides.size()) return j;
    }
    json j = json::array();  // by index, or names that repeat
    for (const MaterialOverride& m : overrides) {
        json entry = materialFields(m);
        if (m.index) entry["index"] = *m.index;
        else if (m.name) entry["name"] = *m.name;
        j.push_back(entry);
    }
    return j;
}

json modelToJson(const ModelDesc& m) {
    json j;
    if (!m.builtin.empty()) j["builtin"] = m.builtin;
    else j["path"] = m.path.string();
    j["transform"] = transformToJson(m.transform);
    j["visible"] = m.visible;
    if (!m.parallax) j["parallax"] = false;
    if (!m.materials.empty()) j["materials"] = materialsToJson(m.materials);
    if (m.gltfSceneIndex) j["scene"] = *m.gltfSceneIndex;
    else if (!m.gltfSceneName.empty()) j["scene"] = m.gltfSceneName;
    if (!m.variant.empty()) j["variant"] = m.variant;
    return j;
}

json lightToJson(const LightDesc& l) {
    json j = {{"type", enumName(lightTypeNames(), l.type)},
              {"color", vec(l.color)},
              {"intensity", num(l.intensity)},
              {"enabled", l.enabled},
              {"shadow", l.castsShadow}};
    if (l.type != LightType::Directional) {
        j["position"] = vec(l.position);
        j["r0"] = num(l.r0);
    }
    if (l.type != LightType::Point) j["direction"] = vec(l.direction);
    if (l.type == LightType::Spot) {
        j["innerCone"] = num(l.innerConeDeg);
        j["outerCone"] = num(l.outerConeDeg);
    }
    return j;
}

json environmentToJson(const EnvironmentDesc& e) {
    json j = {{"type", enumName(environmentKindNames(), e.kind)},
              {"rotation", num(e.rotationDeg)},
              {"intensity", num(e.intensity)}};
    if (e.kind == EnvironmentKind::Panorama) j["file"] = e.file.string();
    if (e.kind == EnvironmentKind::Uniform) j["color"] = vec(e.color);
    if (e.kind == EnvironmentKind::CubeFaces) {
        j["faces"] = json::array();
        for (const auto& f : e.faces) j["faces"].push_back(f.string());
    }
    return j;
}

json cameraToJson(const CameraDesc& c) {
    if (c.mode == CameraMode::Gltf) {
        json j = {{"model", c.model}};
        if (c.gltfName) j["gltf"] = *c.gltfName;
        else j["gltf"] = c.gltfIndex.value_or(0);
        return j;
    }
    json j = {{"fov", num(c.fovDeg)}, {"near", num(c.nearPlane)}, {"far", num(c.farPlane)}};
    if (c.mode == CameraMode::LookAt)
        j["position"] = vec(c.position), j["target"] = vec(c.target), j["up"] = vec(c.up);
    if (c.mode == CameraMode::Auto && c.fill) j["fill"] = num(*c.fill);
    if (c.mode == CameraMode::Auto && c.distance) j["distance"] = num(*c.distance);
    if (c.orbitDeg != 0.0f) j["orbit"] = num(c.orbitDeg);
    return j;
}

json animationToJson(const AnimationDesc& a) {
    json j = {{"fps", num(a.fps)}};
    if (a.frames) j["frames"] = *a.frames;
    if (a.time) j["time"] = num(*a.time);
    if (a.turntable)
        j["turntable"] = {{"rotate", enumName(turntableSubjectNames(), a.turntable->subject)},
                          {"degrees", num(a.turntable->degrees)}};
    if (!a.tracks.empty()) {
        j["tracks"] = json::array();
        for (const TrackDesc& t : a.tracks) {
            json keys = json::array();
            for (const TrackKey& k : t.keys) {
                std::vector<float> v = k.value;
                json value = trackValueJson(t, v);
                if (value.is_array())
                    for (size_t i = 0; i < v.size(); ++i) value[i] = num(v[i]);
                else value = num(v.front());
                keys.push_back({{"frame", num(k.frame)}, {"value", value}});
            }
            j["tracks"].push_back({{"path", t.path},
                                   {"interpolation", enumName(trackInterpolationNames(), t.interpolation)},
                                   {"keys", keys}});
        }
    }
    if (!a.gltf.empty()) {
        j["gltf"] = json::array();
        for (const GltfAnimationRef& g : a.gltf) {
            json entry = {{"model", g.model}};
            if (g.name) entry["animation"] = *g.name;
            else if (g.index) entry["animation"] = *g.index;
            else entry["animation"] = "all";
            j["gltf"].push_back(entry);
        }
    }
    return j;
}

json renderToJson(const RenderSettings& r) {
    json j = {{"width", r.width},
              {"height", r.height},
              {"quality", enumName(qualityNames(), r.quality)},
              {"ibl", enumName(iblModeNames(), r.ibl)},
              {"exposure", num(r.exposureEV)},
              {"tonemap", enumName(toneMapperTable(), r.toneMapper)},
              {"view", enumName(debugViewNames(), r.view)},
              {"filter", enumName(pixelFilterNames(), r.filter)}};
    // What the quality preset sets is written only where it was changed, so that the dump
    // re-parses to the same settings and `--set render.quality=…` on it still takes effect.
    RenderSettings preset;
    applyQualityPreset(preset, r.quality);
    const auto unlessPreset = [&j](const char* key, auto value, auto presetValue) {
        if (value != presetValue) j[key] = value;
    };
    unlessPreset("msaa", r.msaa, preset.msaa);
    unlessPreset("samples", r.iblSamples, preset.iblSamples);
    unlessPreset("prefilterSamples", r.prefilterSamples, preset.prefilterSamples);
    unlessPreset("supersample", r.supersample, preset.supersample);
    unlessPreset("iblDiffuse", r.iblDiffuse, preset.iblDiffuse);
    unlessPreset("multipleScattering", r.multipleScattering, preset.multipleScattering);
    unlessPreset("specularAntiAliasing", r.specularAntiAliasing, preset.specularAntiAliasing);
    unlessPreset("specularOcclusion", r.specularOcclusion, preset.specularOcclusion);
    unlessPreset("horizonOcclusion", r.horizonOcclusion, preset.horizonOcclusion);
    unlessPreset("ambientOcclusion", r.ambientOcclusion, preset.ambientOcclusion);
    unlessPreset("ambientOcclusionSamples", r.ambientOcclusionSamples, preset.ambientOcclusionSamples);
    unlessPreset("ambientOcclusionDistance", r.ambientOcclusionDistance, preset.ambientOcclusionDistance);
    unlessPreset("parallax", r.parallax, preset.parallax);
    unlessPreset("shadows", r.shadows, preset.shadows);
    unlessPreset("shadowMapSize", r.shadowMapSize, preset.shadowMapSize);
    unlessPreset("shadowSoftness", r.shadowSoftness, preset.shadowSoftness);
    switch (r.background) {
        case BackgroundKind::Environment: j["background"] = "environment"; break;
        case BackgroundKind::Transparent: j["background"] = "transparent"; break;
        case BackgroundKind::Color: j["background"] = vec(r.backgroundColor); break;
    }
    return j;
}

}  // namespace

json sceneToJson(const Scene& scene) {
    json j;
    j["version"] = scene.version;
    j["models"] = json::array();
    for (const ModelDesc& m : scene.models) j["models"].push_back(modelToJson(m));
    j["lights"] = json::array();
    for (const LightDesc& l : scene.lights) j["lights"].push_back(lightToJson(l));
    j["gltfLights"] = scene.render.useGltfLights;
    j["environment"] = environmentToJson(scene.environment);
    j["ambient"] = scene.render.ambient ? num(*scene.render.ambient) : json("auto");
    j["camera"] = cameraToJson(scene.camera);
    j["render"] = renderToJson(scene.render);
    j["output"] = json::array();
    for (const auto& o : scene.outputs) j["output"].push_back(o.string());
    if (scene.animation.present) j["animation"] = animationToJson(scene.animation);
    return j;
}

}  // namespace pbr
