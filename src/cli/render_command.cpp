// `pbrender render [SCENE] -o FILE...`: load a scene (or the built-in default), render it once,
// write every requested output from that one image.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/aov.h"
#include "cli/command.h"
#include "cli/outputs.h"
#include "cli/render_report.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/log.h"
#include "core/version.h"
#include "environment/ibl_cache.h"
#include "render/renderer.h"
#include "scene/camera.h"
#include "scene/scene_json.h"

namespace pbr::cli {
namespace {

struct RenderArgs {
    std::string scene;
    std::vector<std::string> outputs;
    std::vector<std::string> sets;
    std::vector<std::string> searchPaths;
    std::string device;
    bool validate = false;
    bool fullFloat = false;
    bool dumpScene = false;
    std::string statsFile;
    std::string aov;
    std::string cacheDir;
    bool noCache = false;
    // Shortcuts for --set render.KEY=VALUE (so they are validated like the scene file).
    std::optional<int> width, height, msaa, samples;
    std::optional<float> exposure;
    std::string tonemap, ibl, view;
};

// Shortcut flags become --sets that keep their flag, so errors name `--tonemap filmic`.
std::vector<FlagOverride> shortcutOverrides(const RenderArgs& a) {
    std::vector<FlagOverride> flags;
    auto add = [&](const char* flag, const char* key, const std::string& text,
                   const std::string& json) {
        flags.push_back({flag, text, std::string("render.") + key + "=" + json});
    };
    if (a.width) add("--width", "width", std::to_string(*a.width), std::to_string(*a.width));
    if (a.height) add("--height", "height", std::to_string(*a.height), std::to_string(*a.height));
    if (a.msaa) add("--msaa", "msaa", std::to_string(*a.msaa), std::to_string(*a.msaa));
    if (a.samples)
        add("--samples", "samples", std::to_string(*a.samples), std::to_string(*a.samples));
    if (a.exposure) {
        char text[32];
        *std::to_chars(text, text + sizeof text - 1, *a.exposure).ptr = '\0';  // shortest: "1.5"
        add("--exposure", "exposure", text, text);
    }
    if (!a.tonemap.empty())
        add("--tonemap", "tonemap", a.tonemap, dumpJson(nlohmann::json(a.tonemap)));
    if (!a.ibl.empty()) add("--ibl", "ibl", a.ibl, dumpJson(nlohmann::json(a.ibl)));
    if (!a.view.empty()) add("--view", "view", a.view, dumpJson(nlohmann::json(a.view)));
    return flags;
}

SceneLoadOptions sceneOptions(const RenderArgs& a) {
    SceneLoadOptions options;
    options.sets = a.sets;
    options.flags = shortcutOverrides(a);
    for (const auto& p : a.searchPaths) options.searchPaths.emplace_back(p);
    return options;
}

// Arguments besides the scene's overrides that change what the output files hold.
std::vector<std::string> provenanceArgs(const RenderArgs& a) {
    std::vector<std::string> args;
    if (!a.aov.empty()) args.insert(args.end(), {"--aov", a.aov});
    if (a.fullFloat) args.push_back("--float");
    return args;
}

Scene resolveScene(const RenderArgs& a) {
    const SceneLoadOptions options = sceneOptions(a);
    if (a.scene.empty()) return applySetsToScene(defaultScene(), options);
    return loadSceneFile(a.scene, options);
}

void writeStats(const std::filesystem::path& file, const RenderStats& stats) {
    nlohmann::json j;
    j["version"] = std::string(version());
    j["device"] = stats.device;
    j["width"] = stats.width;
    j["height"] = stats.height;
    j["msaa"] = stats.msaa;
    j["triangles"] = stats.triangles;
    j["drawCalls"] = stats.drawCalls;
    j["textures"] = stats.textures;
    j["iblCache"] = stats.iblCache;
    j["sceneDeviceBytes"] = stats.deviceBytes;
    j["peakResidentBytes"] = peakResidentBytes();
    for (const auto& [stage, ms] : stats.stageMs) j["stagesMs"][stage] = ms;
    j["totalMs"] = stats.totalMs();
    writeAtomically(file, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << j.dump(2) << "\n";
        if (!out) throw InputError(file.string(), "cannot write stats file");
    });
}

// The scene as recorded in output metadata: relative to the working folder where possible, so
// images made in a checkout do not carry machine paths.
std::string sceneLabel(const Scene& scene) {
    if (scene.sourceFile.empty()) return "builtin:default";
    std::error_code ec;
    const std::filesystem::path relative = scene.sourceFile.lexically_proximate(std::filesystem::current_path(ec));
    return (ec ? scene.sourceFile : relative).string();
}

int runRender(const RenderArgs& a) {
    RenderStats stats;
    StageTimer parseTimer(stats, "parse");
    const Scene scene = resolveScene(a);
    parseTimer.stop();
    if (a.dumpScene) return dumpResolvedScene(scene, a.outputs);
    std::vector<std::filesystem::path> outputs(a.outputs.begin(), a.outputs.end());
    if (outputs.empty()) outputs = scene.outputs;
    checkOutputs(outputs);
    if (!a.statsFile.empty()) checkWritable(a.statsFile);
    warnUnusedDisplaySettings(outputs, a.sets, shortcutOverrides(a));

    const std::vector<DebugView> aovs = a.aov.empty() ? std::vector<DebugView>{} : parseAovList(a.aov);
    const std::filesystem::path cacheDir = a.noCache ? std::filesystem::path()
                                           : a.cacheDir.empty() ? defaultCacheDir()
                                                                : std::filesystem::path(a.cacheDir);
    logResolvedRender(scene, outputs, cacheDir, sceneOptions(a));

    StageTimer deviceTimer(stats, "device");
    Renderer renderer(GpuOptions{.deviceSelector = a.device, .validate = a.validate}, cacheDir);
    deviceTimer.stop();
    renderer.checkSupported(scene.render);
    const LoadedScene loaded = loadScene(scene, stats);
    std::vector<DebugView> views = {scene.render.view};
    views.insert(views.end(), aovs.begin(), aovs.end());
    std::vector<Image> images = renderer.renderViews(loaded, views, stats);
    const Image image = std::move(images.front());

    StageTimer encodeTimer(stats, "encode");
    OutputSettings settings;
    std::optional<AovImage> withAovs;
    if (!aovs.empty()) {
        withAovs = combineAovs(image, aovs, std::vector<Image>(images.begin() + 1, images.end()),
                               computeCamera(loaded, float(scene.render.width) / float(scene.render.height)));
        settings.exr.channelNames = withAovs->names;
    }
    settings.exr.fullFloat = a.fullFloat;
    settings.display = {scene.render.exposureEV, scene.render.toneMapper};
    settings.metadata = {{"Software", "pbrender " + std::string(version())},
                         {"pbrender:version", std::string(version())},
                         {"pbrender:device", renderer.device().name},
                         {"pbrender:driver", renderer.device().driverInfo},
                         {"pbrender:scene", sceneLabel(scene)}};
    addProvenance(settings.metadata,
                  {sceneLabel(scene), a.sets, shortcutOverrides(a), provenanceArgs(a)});
    writeOutputs(outputs, image, withAovs ? &withAovs->image : nullptr, settings);
    encodeTimer.stop();

    log::info(stats.summaryLine());
    logStageTimings(stats);
    for (const auto& path : outputs) log::info("wrote " + path.string());
    if (!a.statsFile.empty()) writeStats(a.statsFile, stats);
    return kExitOk;
}

}  // namespace

Command registerRenderCommand(CLI::App& parent) {
    auto args = std::make_shared<RenderArgs>();
    auto* sub = parent.add_subcommand("render", "Render a scene file (or the built-in sphere grid) to EXR/PNG");
    sub->add_option("scene", args->scene, "Scene JSON file (docs/scene-format.md); omitted: the built-in default scene")
        ->check(CLI::ExistingFile);
    sub->add_option(
        "-o,--output", args->outputs,
        "Output file, repeatable; by extension: .exr linear radiance (half; --float for 32-bit), "
        ".png 8-bit sRGB after exposure and tone mapping; missing folders are created");
    sub->add_option("--set", args->sets, "Override a scene value, repeatable: PATH=VALUE, e.g. camera.fov=30");
    sub->add_option("--search-path", args->searchPaths, "Extra folder to resolve relative scene paths in, repeatable");
    sub->add_option("--width", args->width, "Image width in pixels (render.width)");
    sub->add_option("--height", args->height, "Image height in pixels (render.height)");
    sub->add_option("--msaa", args->msaa, "MSAA samples 1/2/4/8 as the device allows (render.msaa, default 4)");
    sub->add_option("--samples", args->samples, "IBL importance samples per pixel (render.samples, default 16)");
    sub->add_option("--exposure", args->exposure, "Exposure in EV for PNG output (render.exposure, default 0)");
    sub->add_option("--tonemap", args->tonemap, "PNG tone mapper: none, reinhard, aces, neutral (default neutral)");
    sub->add_option("--ibl", args->ibl, "Image-based lighting: importance, split-sum, off (render.ibl)");
    sub->add_option("--view", args->view, "Debug view: final, basecolor, normal, ..., depth (render.view)");
    sub->add_option("--device", args->device, "Vulkan device: INDEX or NAME-SUBSTRING (see 'pbrender info')");
    sub->add_flag("--validate", args->validate, "Enable Vulkan validation; any validation message fails the render");
    sub->add_flag("--float", args->fullFloat, "Write EXR as 32-bit float instead of half");
    sub->add_flag("--dump-scene", args->dumpScene,
                  "Print the resolved scene as JSON on stdout and exit: every default, the camera "
                  "as look-at, the -o outputs");
    sub->add_option("--stats", args->statsFile, "Write per-stage timings and counts as JSON");
    sub->add_option("--aov", args->aov,
                    "Extra EXR channels, comma-separated debug views, e.g. basecolor,normal,depth "
                    "(normal → N.X/Y/Z in [-1,1], depth → Z in scene units, others → VIEW.R/G/B)");
    sub->add_option("--cache-dir", args->cacheDir,
                    "Folder of the pre-computed IBL cache (default: $XDG_CACHE_HOME/pbrender or ~/.cache/pbrender)");
    sub->add_flag("--no-cache", args->noCache, "Neither read nor write the IBL cache");
    return {sub, [args] { return runRender(*args); }};
}

}  // namespace pbr::cli
