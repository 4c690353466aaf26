#include "cli/render_options.h"

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"

namespace pbr::cli {
namespace {

void addShortcut(std::vector<std::string>& sets, const char* key, const std::string& value) {
    sets.push_back(std::string("render.") + key + "=" + value);
}

std::vector<std::string> allSets(const RenderArgs& a) {
    std::vector<std::string> sets = a.sets;
    if (a.width) addShortcut(sets, "width", std::to_string(*a.width));
    if (a.height) addShortcut(sets, "height", std::to_string(*a.height));
    if (a.msaa) addShortcut(sets, "msaa", std::to_string(*a.msaa));
    if (a.samples) addShortcut(sets, "samples", std::to_string(*a.samples));
    if (a.exposure) addShortcut(sets, "exposure", nlohmann::json(*a.exposure).dump());
    if (!a.tonemap.empty()) addShortcut(sets, "tonemap", nlohmann::json(a.tonemap).dump());
    if (!a.ibl.empty()) addShortcut(sets, "ibl", nlohmann::json(a.ibl).dump());
    if (!a.view.empty()) addShortcut(sets, "view", nlohmann::json(a.view).dump());
    if (!a.quality.empty()) addShortcut(sets, "quality", nlohmann::json(a.quality).dump());
    if (a.supersample) addShortcut(sets, "supersample", std::to_string(*a.supersample));
    return sets;
}

}  // namespace

Scene resolveScene(const RenderArgs& a, const std::string& sceneFile) {
    SceneLoadOptions options;
    options.sets = allSets(a);
    for (const auto& p : a.searchPaths) options.searchPaths.emplace_back(p);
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
