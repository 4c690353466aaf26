// Where the frames of `pbrender render` go: the outputs of each scene (-o or the scene's own),
// their expansion per frame, and the checks that run before anything renders.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/render_options.h"
#include "cli/run_files.h"
#include "scene/loaded_scene.h"

namespace pbr::cli {

// Outputs of one scene: -o (with {scene} when there are several scenes) or the scene's own list.
// Throws InputError for several scenes and an -o without {scene}.
std::vector<std::filesystem::path> outputsFor(const RenderArgs& args, const Scene& scene,
                                              size_t sceneCount);

// Each pattern expanded for `frame` ({scene} becomes `stem`).
std::vector<std::filesystem::path> framePaths(const std::vector<std::filesystem::path>& patterns,
                                              int frame, const std::string& stem);

// A pattern's {scene} filled in, its frame placeholder kept (what --dump-scene shows).
std::string withSceneName(const std::filesystem::path& pattern, const std::string& stem);

// Whether every path is an existing file (false for none): --skip-existing.
bool allExist(const std::vector<std::filesystem::path>& paths);

// Before anything renders: the patterns, extensions and writability of a scene's outputs and of
// its video. Missing folders are fine (they are created). Throws InputError.
void checkSceneOutputsEarly(const RenderArgs& args, const Scene& scene, size_t sceneCount);

// Once the frames are known: every output needs a frame pattern when there are several frames;
// the first frame's outputs are checked and their folders created (a pattern's folder holds every
// frame: the frame number may only appear in the file name). Throws InputError.
// What one scene's run writes at `frame`: its outputs (role "-o" or "SCENE:/output") and video.
std::vector<RunFile> sceneOutputFiles(const RenderArgs& args, const Scene& scene, size_t sceneCount,
                                      int frame);

// Once a scene's models are loaded: no frame's output may be one of the files the scene read
// (scene file, models with their buffers and images, textures, environment). Throws InputError.
void refuseOverwritingSceneInputs(const RenderArgs& args, const LoadedScene& loaded,
                                  const std::vector<int>& frames, size_t sceneCount);

void prepareSceneOutputs(const std::vector<std::filesystem::path>& patterns,
                         const std::vector<int>& frames, const std::string& stem);

}  // namespace pbr::cli
