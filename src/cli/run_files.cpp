#include "cli/run_files.h"

#include "core/error.h"
#include "core/input_file.h"
#include "scene/scene_diagnostics.h"

namespace fs = std::filesystem;

namespace pbr::cli {

std::vector<RunFile> sceneInputs(const Scene& scene) {
    std::vector<RunFile> inputs;
    if (scene.sourceFile.empty()) return inputs;
    const std::string file = displayName(scene.sourceFile);
    inputs.push_back({scene.sourceFile, "the scene file"});
    for (size_t i = 0; i < scene.models.size(); ++i) {
        const ModelDesc& m = scene.models[i];
        const std::string at = file + ":/models/" + std::to_string(i);
        if (!m.path.empty()) inputs.push_back({m.path, at + "/path"});
        for (const MaterialOverride& o : m.materials) {
            for (const auto& [key, texture] : MaterialOverride::textureOverrides(o))
                if (*texture) inputs.push_back({**texture, o.where + "/" + key});
        }
    }
    const EnvironmentDesc& e = scene.environment;
    if (!e.file.empty()) inputs.push_back({e.file, file + ":/environment/file"});
    for (const fs::path& face : e.faces) inputs.push_back({face, file + ":/environment/faces"});
    return inputs;
}

std::vector<RunFile> modelInputs(const Model& model, size_t index) {
    std::vector<RunFile> inputs;
    for (const fs::path& f : model.files)
        inputs.push_back({f, "a file of model " + std::to_string(index) + " (" +
                                 model.source.filename().string() + ")"});
    return inputs;
}

void refuseOverwritingInputs(const std::vector<RunFile>& outputs,
                             const std::vector<RunFile>& inputs) {
    std::error_code ec;
    for (const RunFile& out : outputs) {
        if (!fs::exists(out.path, ec)) continue;  // inputs exist, so a new file is none of them
        for (const RunFile& in : inputs)
            if (sameFile(out.path, in.path))
                throw InputError(out.role + " " + out.path.string(),
                                 "is also " + in.role + " (" + in.path.string() +
                                     "), an input of this run; refusing to overwrite it");
    }
}

void refuseDuplicateOutputs(const std::vector<RunFile>& outputs) {
    for (size_t i = 0; i < outputs.size(); ++i)
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (sameFile(outputs[i].path, outputs[j].path))
                throw InputError(outputs[j].role + " " + outputs[j].path.string(),
                                 "is the same file as " + outputs[i].role + " " +
                                     outputs[i].path.string() +
                                     "; each output of a run needs its own file");
}

}  // namespace pbr::cli
