// The top level of a scene document, camera and render settings, and reading the file itself.
#include "core/input_file.h"
#include "core/json_text.h"
#include "image/image_io.h"
#include "scene/scene_parse_parts.h"

namespace fs = std::filesystem;

namespace pbr {

namespace {

constexpr int kFormatVersion = 1;
const std::vector<std::string> kTopKeys = {"version", "description", "models",      "lights",
                                           "environment", "ambient", "gltfLights", "camera",
                                           "render",  "output", "animation"};
const std::vector<std::string> kCameraKeys = {
    "position", "target", "up", "fov", "near", "far", "gltf", "model", "orbit", "fill", "distance"};
const std::vector<std::string> kRenderKeys = {
    "width",      "height",       "msaa",        "ibl",        "samples",           "iblDiffuse",
    "prefilterSamples", "exposure", "tonemap",   "view",       "background",        "quality",
    "supersample", "filter",      "multipleScattering", "specularAntiAliasing", "specularOcclusion",
    "horizonOcclusion", "ambientOcclusion", "ambientOcclusionSamples", "ambientOcclusionDistance", "parallax",
    "shadows", "shadowMapSize", "shadowSoftness"};

void parseGltfCamera(ObjectReader& r, CameraDesc& c, const std::vector<ModelDesc>& models) {
    Diagnostics& d = r.diag;
    c.mode = CameraMode::Gltf;
    for (const char* key :
         {"position", "target", "up", "fov", "near", "far", "orbit", "fill", "distance"})
        if (r.get(key)) d.error(r.at(key), "'" + std::string(key) + "' cannot be combined with 'gltf' "
                                           "(the glTF camera defines it)");
    const json& g = *r.get("gltf");
    if (g.is_string()) c.gltfName = g.get<std::string>();
    else if (auto i = readInteger(d, g, r.at("gltf"), 0, 1 << 20)) c.gltfIndex = *i;
    if (models.empty()) {
        d.error(r.at("gltf"), "a glTF camera needs a model, but the scene has none");
        return;
    }
    std::optional<int> model = r.get("model") ? std::nullopt : std::optional<int>(0);
    r.integer("model", model, 0, (long long)models.size() - 1);
    if (!model) return;  // reported
    c.model = *model;
    if (c.model >= 0 && size_t(c.model) < models.size() && !models[c.model].builtin.empty())
        d.error(r.get("model") ? r.at("model") : r.ptr,
                "model " + std::to_string(c.model) + " is builtin '" + models[c.model].builtin +
                    "', which has no cameras");
}

void parseOutputs(ParseContext& ctx, const json& v, const std::string& ptr,
                  std::vector<fs::path>& out) {
    std::vector<std::pair<const json*, std::string>> items;
    if (v.is_string()) items.emplace_back(&v, ptr);
    else if (v.is_array())
        for (size_t i = 0; i < v.size(); ++i) items.emplace_back(&v[i], childPointer(ptr, i));
    else ctx.diag.error(ptr, std::string("expected a path or an array of paths, got ") + v.type_name());
    for (const auto& [item, at] : items) {
        const auto text = readString(ctx.diag, *item, at);
        if (!text) continue;
        if (!outputKindFor(*text)) {
            ctx.diag.error(at, "output '" + *text + "' has an unsupported extension; use .png or .exr");
            continue;
        }
        out.push_back(absoluteNormal(ctx.sceneDir / *text));
    }
}

}  // namespace

CameraDesc parseCamera(ParseContext& ctx, const json& v, const std::string& ptr,
                       const std::vector<ModelDesc>& models) {
    Diagnostics& d = ctx.diag;
    CameraDesc c;
    ObjectReader r(d, v, ptr, kCameraKeys);
    if (!r.ok) return c;
    if (r.get("gltf")) {
        parseGltfCamera(r, c, models);
        return c;
    }
    if (r.get("model")) d.error(r.at("model"), "'model' is only used with 'gltf'");
    const bool lookAt = r.get("position") || r.get("target") || r.get("up");
    if (lookAt) {
        c.mode = CameraMode::LookAt;
        r.require("position", "(a camera with 'target' or 'up' needs a position)");
        r.vec3("position", c.position);
        r.vec3("target", c.target);
        if (const json* up = r.get("up")) {
            if (auto u = readVec3(d, *up, r.at("up"), kAny)) {
                if (glm::length(*u) < 1e-6f) d.error(r.at("up"), "up has zero length");
                else c.up = *u;
            }
        }
        const glm::vec3 view = c.target - c.position;
        if (glm::length(view) < 1e-6f)
            d.error(r.ptr, "camera position and target coincide");
        else if (glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) < 1e-4f)
            d.error(r.get("up") ? r.at("up") : r.ptr, "up is parallel to the viewing direction");
    }
    for (const char* key : {"fill", "distance"})
        if (lookAt && r.get(key))
            d.error(r.at(key), "'" + std::string(key) +
                                   "' is for the automatic camera; a look-at camera "
                                   "has its own position");
    if (r.get("fill") && r.get("distance"))
        d.error(r.at("distance"), "give 'fill' or 'distance', not both");
    r.number("fill", c.fill, kPositive);
    r.number("distance", c.distance, kPositive);
    r.number("fov", c.fovDeg, Range{0.0, 180.0, true, true});
    r.number("orbit", c.orbitDeg, Range{-36000.0, 36000.0});
    r.number("near", c.nearPlane, kNonNegative);
    r.number("far", c.farPlane, kNonNegative);
    if (c.nearPlane > 0.0f && c.farPlane > 0.0f && c.farPlane <= c.nearPlane)
        d.error(r.at("far"), "far must be greater than near");
    return c;
}

void parseRender(ParseContext& ctx, const json& v, const std::string& ptr, RenderSettings& s) {
    Diagnostics& d = ctx.diag;
    ObjectReader r(d, v, ptr, kRenderKeys);
    if (!r.ok) return;
    // The preset first: it only supplies defaults, every key given beside it wins.
    Quality quality = s.quality;
    r.enumeration("quality", quality, qualityNames(), "quality");
    if (r.get("quality")) applyQualityPreset(s, quality);
    r.integer("width", s.width, 1, 16384);
    r.integer("height", s.height, 1, 16384);
    if (const json* m = r.get("msaa")) {
        if (auto x = readInteger(d, *m, r.at("msaa"), -(1 << 30), 1 << 30)) {
            if (*x == 1 || *x == 2 || *x == 4 || *x == 8) s.msaa = *x;
            else d.error(r.at("msaa"), "msaa must be 1, 2, 4 or 8, got " + std::to_string(*x));
        }
    }
    r.enumeration("ibl", s.ibl, iblModeNames(), "ibl mode");
    r.integer("samples", s.iblSamples, 1, 65536);
    r.integer("prefilterSamples", s.prefilterSamples, 1, 65536);
    r.boolean("iblDiffuse", s.iblDiffuse);
    r.integer("supersample", s.supersample, 1, 4);
    if (const uint64_t shaded = shadedSamplesPerFrame(s); shaded > kMaxShadedSamplesPerFrame)
        d.error(r.get("samples") ? r.at("samples") : ptr,
                std::to_string(shaded >> 30) + " Gi shaded samples per frame (" + std::to_string(s.width) + "x" +
                    std::to_string(s.height) + " pixels x supersample " + std::to_string(s.supersample) + "² x " +
                    std::to_string(s.ibl == IblMode::Importance ? s.iblSamples : 1) +
                    " IBL samples), above the ceiling of 16 Gi (hours per frame on a CPU device): lower "
                    "samples, supersample or the size");
    r.enumeration("filter", s.filter, pixelFilterNames(), "pixel filter");
    r.boolean("multipleScattering", s.multipleScattering);
    r.boolean("specularAntiAliasing", s.specularAntiAliasing);
    r.boolean("specularOcclusion", s.specularOcclusion);
    r.boolean("horizonOcclusion", s.horizonOcclusion);
    r.boolean("ambientOcclusion", s.ambientOcclusion);
    r.integer("ambientOcclusionSamples", s.ambientOcclusionSamples, 1, 4096);
    r.number("ambientOcclusionDistance", s.ambientOcclusionDistance, Range{1e-4, 1e4});
    r.boolean("parallax", s.parallax);
    r.boolean("shadows", s.shadows);
    r.integer("shadowMapSize", s.shadowMapSize, 16, 8192);
    r.number("shadowSoftness", s.shadowSoftness, Range{0.0, 16.0});
    r.number("exposure", s.exposureEV, Range{-64.0, 64.0});
    r.enumeration("tonemap", s.toneMapper, toneMapperTable(), "tone mapper");
    r.enumeration("view", s.view, debugViewNames(), "view");
    if (const json* b = r.get("background")) {
        if (b->is_string()) {
            const std::string name = b->get<std::string>();
            if (name == "environment") s.background = BackgroundKind::Environment;
            else if (name == "transparent") s.background = BackgroundKind::Transparent;
            else
                d.error(r.at("background"),
                        unknownNameMessage("background", name, {"environment", "transparent"}) +
                            " (or an [r, g, b] / [r, g, b, a] colour)");
        } else if (auto c = readColor(d, *b, r.at("background"), true, kNonNegative)) {
            s.background = BackgroundKind::Color;
            s.backgroundColor = *c;
        }
    }
}

Scene parseScene(const json& doc, const fs::path& sourceFile, const SceneLoadOptions& options) {
    return parseSceneDocument(doc, sourceFile, options, {});
}

Scene parseSceneDocument(const json& doc, const fs::path& sourceFile,
                         const SceneLoadOptions& options,
                         const std::vector<AppliedOverride>& overrides) {
    ParseContext ctx{
        Diagnostics{displayName(sourceFile), {}, overrides}, searchRoots(sourceFile, options), {}};
    ctx.sceneDir = ctx.roots.front().dir;
    Scene scene;
    if (!sourceFile.empty()) scene.sourceFile = absoluteNormal(sourceFile);
    scene.allowExternalPaths = options.allowExternalPaths;
    ObjectReader r(ctx.diag, doc, "", kTopKeys);
    if (!r.ok) ctx.diag.throwIfAny();

    r.require("version", "(this pbrender reads version " + std::to_string(kFormatVersion) + ")");
    if (const json* v = r.get("version")) {
        if (auto n = readInteger(ctx.diag, *v, r.at("version"), 0, 1 << 30)) {
            if (*n != kFormatVersion)
                ctx.diag.error(r.at("version"), "unsupported scene format version " +
                                                    std::to_string(*n) + "; this pbrender reads version " +
                                                    std::to_string(kFormatVersion));
            else scene.version = *n;
        }
    }
    if (const json* d = r.get("description")) readString(ctx.diag, *d, r.at("description"));
    if (const json* m = r.get("models")) scene.models = parseModels(ctx, *m, r.at("models"));
    if (const json* l = r.get("lights")) scene.lights = parseLights(ctx, *l, r.at("lights"));
    if (const json* e = r.get("environment"))
        scene.environment = parseEnvironment(ctx, *e, r.at("environment"));
    if (const json* a = r.get("ambient")) {  // a number >= 0, or "auto" (the default)
        if (a->is_string()) {
            if (*a != "auto") ctx.diag.error(r.at("ambient"), "expected a number >= 0 or \"auto\", got \"" +
                                                                  a->get<std::string>() + "\"");
        } else if (auto x = readNumber(ctx.diag, *a, r.at("ambient"), kNonNegative)) {
            scene.render.ambient = *x;
        }
    }
    r.boolean("gltfLights", scene.render.useGltfLights);
    if (const json* c = r.get("camera")) scene.camera = parseCamera(ctx, *c, r.at("camera"), scene.models);
    if (const json* s = r.get("render")) parseRender(ctx, *s, r.at("render"), scene.render);
    if (const json* o = r.get("output")) parseOutputs(ctx, *o, r.at("output"), scene.outputs);
    if (const json* a = r.get("animation")) {
        scene.animation = parseAnimation(ctx, *a, r.at("animation"), scene.models);
        json base = doc;
        base.erase("animation");
        scene.animation.document = std::make_shared<const json>(std::move(base));
        scene.animation.searchPaths = options.searchPaths;
        if (ctx.diag.problems.empty()) validateTracks(ctx, scene.animation, sourceFile);
    }
    ctx.diag.throwIfAny();
    return scene;
}

Scene loadSceneFile(const fs::path& file, const SceneLoadOptions& options) {
    const std::string name = file.string();
    // Only a regular file of at most kMaxSceneFileBytes is opened: a FIFO or /dev/zero given as
    // the scene would block or grow memory without end.
    std::string text;
    try {
        text = readInputFile(file, kMaxSceneFileBytes, "a scene file");
    } catch (const InputFileError& e) {
        const bool missing = notRegularFileReason(file) == "not found";
        throw SceneError({{name, "cannot read scene file: " + e.problem(), missing}});
    }

    json doc;
    try {
        doc = parseJsonText(text, name, {.allowComments = true});
    } catch (const JsonTextError& e) {
        throw SceneError({{e.where(), e.problem(), false}});
    }
    const std::vector<AppliedOverride> applied = applyOverrides(doc, options);
    return parseSceneDocument(doc, file, options, applied);
}

}  // namespace pbr
