#include "cli/render_report.h"

#include <cstdio>

#include "anim/frame_scene.h"
#include "core/json_text.h"
#include "core/log.h"
#include "core/shell_quote.h"
#include "core/version.h"
#include "image/image_io.h"
#include "scene/camera.h"
#include "scene/loaded_scene.h"
#include "scene/scene_paths.h"

namespace fs = std::filesystem;

namespace pbr::cli {
namespace {

bool setsKey(const std::string& assignment, const std::string& key) {
    return assignment.compare(0, key.size() + 1, key + "=") == 0;
}

std::string environmentSource(const EnvironmentDesc& e) {
    switch (e.kind) {
        case EnvironmentKind::Panorama:
            return "panorama " + e.file.string();
        case EnvironmentKind::CubeFaces: {
            std::string faces;
            for (const fs::path& f : e.faces) faces += (faces.empty() ? "" : ", ") + f.string();
            return "cube map " + faces;
        }
        case EnvironmentKind::Uniform:
            return "uniform colour";
        case EnvironmentKind::Sky:
            return "procedural sky";
        case EnvironmentKind::Studio:
            return "procedural studio";
    }
    return "?";
}

}  // namespace

int dumpResolvedScene(Scene scene, const std::vector<std::string>& outputs) {
    if (!outputs.empty()) {
        scene.outputs.clear();
        for (const std::string& o : outputs) scene.outputs.push_back(absoluteNormal(o));
    }
    if (scene.camera.mode != CameraMode::LookAt) {
        RenderStats stats;
        LoadedScene loaded = loadScene(scene, stats);
        // An animation frames all its frames at once (glTF clips move the models): the camera a
        // batch renders with.
        if (scene.animation.present) loaded.framing = anim::FrameEvaluator(loaded).framing();
        const float aspect = float(scene.render.width) / float(scene.render.height);
        if (const std::optional<CameraDesc> camera = resolvedLookAt(loaded, aspect))
            scene.camera = *camera;
        else
            log::warn(
                "the orthographic glTF camera stays a glTF camera reference in the dump: a look-at "
                "camera cannot express it");
    }
    std::printf("%s\n", dumpJson(sceneToJson(scene), 2).c_str());
    return 0;
}

std::string reproduceCommand(const RenderProvenance& p) {
    std::vector<std::string> words = {"pbrender", "render"};
    if (p.scene != "builtin:default") words.push_back(p.scene);
    for (const std::string& set : p.sets) words.insert(words.end(), {"--set", set});
    for (const FlagOverride& f : p.flags) words.insert(words.end(), {f.flag, f.value});
    words.insert(words.end(), p.moreArgs.begin(), p.moreArgs.end());
    return shellJoin(words);
}

void addProvenance(ImageMetadata& metadata, const RenderProvenance& p) {
    nlohmann::json sets = nlohmann::json::array();
    for (const std::string& set : p.sets) sets.push_back(set);
    for (const FlagOverride& f : p.flags) sets.push_back(f.assignment);
    metadata["pbrender:command"] = reproduceCommand(p);
    metadata["pbrender:sets"] = dumpJson(sets);
    metadata["pbrender:commit"] = std::string(buildCommit());
    metadata["pbrender:build"] = std::string(buildType());
}

void warnUnusedDisplaySettings(const std::vector<fs::path>& outputs,
                               const std::vector<std::string>& sets,
                               const std::vector<FlagOverride>& flags) {
    for (const fs::path& o : outputs)
        if (outputKindFor(o) != OutputKind::Exr) return;
    std::vector<std::string> unused;
    for (const FlagOverride& f : flags)
        if (f.flag == "--exposure" || f.flag == "--tonemap") unused.push_back(flagOrigin(f));
    for (size_t i = 0; i < sets.size(); ++i)
        if (setsKey(sets[i], "render.exposure") || setsKey(sets[i], "render.tonemap"))
            unused.push_back(setOrigin(i, sets[i]));
    if (unused.empty()) return;
    std::string list;
    for (const std::string& u : unused) list += (list.empty() ? "" : ", ") + u;
    log::warn(
        list + (unused.size() > 1 ? " have" : " has") +
        " no effect: every output is EXR, which holds linear radiance; exposure and tone mapping "
        "apply to PNG outputs only");
}

void logResolvedRender(const Scene& scene, const std::vector<fs::path>& outputs,
                       const fs::path& cacheDir, const SceneLoadOptions& options) {
    if (log::level() != log::Level::Verbose) return;
    log::verbose("scene: " + (scene.sourceFile.empty() ? std::string("built-in default scene")
                                                       : scene.sourceFile.string()));
    for (const SearchRoot& root : searchRoots(scene.sourceFile, options))
        log::verbose("  search path: " + root.dir.string() + " (" + root.label + ")");
    for (size_t i = 0; i < scene.models.size(); ++i) {
        const ModelDesc& m = scene.models[i];
        log::verbose("  model " + std::to_string(i) + ": " +
                     (m.builtin.empty() ? m.path.string() : "builtin " + m.builtin) +
                     (m.visible ? "" : " (invisible)"));
    }
    log::verbose("  environment: " + environmentSource(scene.environment));
    log::verbose("  IBL cache: " + (cacheDir.empty() ? std::string("off (--no-cache)")
                                                     : absoluteNormal(cacheDir).string()));
    for (const fs::path& o : outputs) log::verbose("  output: " + absoluteNormal(o).string());
}

void logStageTimings(const RenderStats& stats) {
    if (log::level() != log::Level::Verbose) return;
    char line[128];
    log::verbose("device: " + stats.device);
    for (const auto& [stage, ms] : stats.stageMs) {
        std::snprintf(line, sizeof line, "  %-12s %9.1f ms", stage.c_str(), ms);
        log::verbose(line);
    }
    std::snprintf(line, sizeof line, "  %-12s %9.1f ms", "total", stats.totalMs());
    log::verbose(line);
    std::snprintf(line, sizeof line, "  peak memory  %9.1f MiB",
                  double(peakResidentBytes()) / (1 << 20));
    log::verbose(line);
}

}  // namespace pbr::cli
