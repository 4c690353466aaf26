// The options of `pbrender render` (registered in render_command.cpp, run by batch_runner.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_json.h"

namespace pbr::cli {

struct RenderArgs {
    std::vector<std::string> scenes;  // none: the built-in default scene
    std::vector<std::string> outputs;
    std::vector<std::string> sets;
    std::vector<std::string> searchPaths;
    bool allowExternalPaths = false;  // glTF URIs may leave the model's folder (docs/gltf-support.md)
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
    std::string tonemap, ibl, view, quality;
    std::optional<int> supersample;
    // Batch (docs/batch.md).
    std::string frames;        // --frames A-B[:STEP]
    std::optional<int> frame;  // --frame N
    std::string shard;         // --shard I/N
    bool skipExisting = false;
    std::string video;      // --video FILE.mp4
    int progressEvery = 1;  // plain progress: a line per N frames
};

// The shortcut flags (--width, --tonemap, ...) as overrides that keep their flag, so errors name
// `--tonemap filmic`; applied after the --sets.
std::vector<FlagOverride> shortcutOverrides(const RenderArgs& args);

// How scenes are resolved: --set values, the shortcut flags and --search-path folders.
SceneLoadOptions sceneOptions(const RenderArgs& args);

// Arguments besides the scene's overrides that change what the output files hold (--aov,
// --float): recorded in the image metadata with the overrides.
std::vector<std::string> provenanceArgs(const RenderArgs& args);

// The scene of one positional argument ("" = the built-in default) with --set and the shortcuts
// applied. Throws SceneError.
Scene resolveScene(const RenderArgs& args, const std::string& sceneFile);

// How output metadata and messages name a scene: relative to the working folder where possible.
std::string sceneLabel(const Scene& scene);

// The scene file's stem ("default" for the built-in scene): what {scene} in a pattern becomes.
std::string sceneStem(const Scene& scene);

}  // namespace pbr::cli
