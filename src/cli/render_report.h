// What the render command says about a render besides the image: the resolved scene as JSON
// (--dump-scene), the provenance written into image metadata, warnings about flags that change
// nothing, and the -v details (resolved paths, timings). Kept apart from render_command.cpp, which
// only calls these.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/render_stats.h"
#include "image/image.h"
#include "scene/scene.h"
#include "scene/scene_json.h"

namespace pbr::cli {

// --dump-scene: prints the resolved scene on stdout with the camera made explicit (automatic and
// glTF cameras become the look-at camera they resolve to, so the framing can be copied) and the -o
// outputs (absolute) as "output". Loads the models when the camera needs their bounds.
int dumpResolvedScene(Scene scene, const std::vector<std::string>& outputs);

// Where an image came from, recorded in its metadata so the image can be reproduced from itself.
struct RenderProvenance {
    std::string scene;                  // as in pbrender:scene ("builtin:default" or a path)
    std::vector<std::string> sets;      // --set values, in order
    std::vector<FlagOverride> flags;    // shortcut flags (--width, --tonemap, ...)
    std::vector<std::string> moreArgs;  // other arguments that change the file: --aov L, --float
};

// "pbrender render scenes/a.json --set 'camera.fov=30' --width 256": the command that renders the
// same pixels (outputs left out: the image itself is the output).
std::string reproduceCommand(const RenderProvenance& p);

// Adds pbrender:command (reproduceCommand), pbrender:sets (JSON array of the applied PATH=VALUE
// assignments, flags included, in order), pbrender:commit and pbrender:build.
void addProvenance(ImageMetadata& metadata, const RenderProvenance& p);

// Warns when --exposure/--tonemap (or --set render.exposure/render.tonemap) are given but every
// output is EXR, which stays linear and ignores them.
void warnUnusedDisplaySettings(const std::vector<std::filesystem::path>& outputs,
                               const std::vector<std::string>& sets,
                               const std::vector<FlagOverride>& flags);

// -v: the scene file, search roots, each model, the environment, the cache folder and outputs,
// all as resolved absolute paths.
void logResolvedRender(const Scene& scene, const std::vector<std::filesystem::path>& outputs,
                       const std::filesystem::path& cacheDir, const SceneLoadOptions& options);

// -v: one line per stage with its time, after the render.
void logStageTimings(const RenderStats& stats);

}  // namespace pbr::cli
