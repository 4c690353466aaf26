#include "cli/render_options.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/json_text.h"
#include "scene/scene_json.h"

namespace pbr::cli {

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
        // 1e300 reaches us as a float infinity: say what it is rather than quoting "inf".
        if (!std::isfinite(*a.exposure))
            throw InputError("--exposure", "/render/exposure: not a finite number (NaN, infinity or "
                                           "beyond a float's range); expected EV in [-64, 64]");
        char text[32];
        *std::to_chars(text, text + sizeof text - 1, *a.exposure).ptr = '\0';  // shortest: "1.5"
        add("--exposure", "exposure", text, text);
    }
    if (!a.tonemap.empty())
        add("--tonemap", "tonemap", a.tonemap, dumpJson(nlohmann::json(a.tonemap)));
    if (!a.ibl.empty()) add("--ibl", "ibl", a.ibl, dumpJson(nlohmann::json(a.ibl)));
    if (!a.view.empty()) add("--view", "view", a.view, dumpJson(nlohmann::json(a.view)));
    if (!a.quality.empty()) add("--quality", "quality", a.quality, dumpJson(nlohmann::json(a.quality)));
    if (a.supersample)
        add("--supersample", "supersample", std::to_string(*a.supersample), std::to_string(*a.supersample));
    return flags;
}

SceneLoadOptions sceneOptions(const RenderArgs& a) {
    SceneLoadOptions options;
    options.sets = a.sets;
    options.flags = shortcutOverrides(a);
    for (const auto& p : a.searchPaths) options.searchPaths.emplace_back(p);
    options.allowExternalPaths = a.allowExternalPaths;
    return options;
}

std::vector<std::string> provenanceArgs(const RenderArgs& a) {
    std::vector<std::string> args;
    if (!a.aov.empty()) args.insert(args.end(), {"--aov", a.aov});
    if (a.fullFloat) args.push_back("--float");
    return args;
}

Scene resolveScene(const RenderArgs& a, const std::string& sceneFile) {
    const SceneLoadOptions options = sceneOptions(a);
    if (sceneFile.empty()) return applySetsToScene(defaultScene(), options);
    return loadSceneFile(sceneFile, options);
}

std::string sceneLabel(const Scene& scene) {
    if (scene.sourceFile.empty()) return "builtin:default";
    std::error_code ec;
    const std::filesystem::path relative =
        scene.sourceFile.lexically_proximate(std::filesystem::current_path(ec));
    return (ec ? scene.sourceFile : relative).string();
}

std::string sceneStem(const Scene& scene) {
    return scene.sourceFile.empty() ? std::string("default") : scene.sourceFile.stem().string();
}

}  // namespace pbr::cli
