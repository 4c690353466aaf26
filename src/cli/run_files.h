// The files one `pbrender render` run reads and writes, so that no output overwrites an input of
// the same run and no two outputs name the same file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assets/model.h"
#include "scene/scene.h"

namespace pbr::cli {

// A file of the run and what it is, for messages: "the scene file", "scene.json:/models/0/path".
struct RunFile {
    std::filesystem::path path;
    std::string role;
};

// What a parsed scene reads: the scene file, its glTF models, texture overrides and environment
// images.
std::vector<RunFile> sceneInputs(const Scene& scene);

// What a loaded glTF model read: the .gltf/.glb and its external buffers and images.
std::vector<RunFile> modelInputs(const Model& model, size_t index);

// Throws InputError naming an output that is the same file as an input (by filesystem identity:
// links included), e.g. "-o tex.png: is also scene.json:/models/0/materials/0/baseColorTexture
// (/abs/tex.png), an input of this run; refusing to overwrite it".
void refuseOverwritingInputs(const std::vector<RunFile>& outputs,
                             const std::vector<RunFile>& inputs);

// Throws InputError when two outputs name the same file ("--stats a.png: is also -o a.png").
void refuseDuplicateOutputs(const std::vector<RunFile>& outputs);

}  // namespace pbr::cli
