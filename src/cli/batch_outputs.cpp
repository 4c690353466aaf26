#include "cli/batch_outputs.h"

#include "anim/frame_set.h"
#include "cli/outputs.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "scene/scene_diagnostics.h"

namespace pbr::cli {

namespace fs = std::filesystem;

namespace {

// A scene file from a pull request must not write over arbitrary files: its own outputs stay in
// its folder tree unless the command line says otherwise (-o is the caller's choice and is free).
void refuseSceneOutputsOutsideItsFolder(const RenderArgs& a, const Scene& scene) {
    if (a.allowExternalPaths || scene.sourceFile.empty()) return;
    const fs::path sceneDir = fs::absolute(scene.sourceFile).lexically_normal().parent_path();
    for (size_t i = 0; i < scene.outputs.size(); ++i) {
        const fs::path inside = scene.outputs[i].lexically_relative(sceneDir);
        if (inside.empty() || *inside.begin() == "..")
            throw InputError(displayName(scene.sourceFile) + ":/output" +
                                 (scene.outputs.size() > 1 ? "/" + std::to_string(i) : ""),
                             "'" + scene.outputs[i].string() +
                                 "' is outside the scene's folder; a scene's own outputs must stay "
                                 "in it (use a relative path without '..', -o on the command line, "
                                 "or --allow-external-paths)");
    }
}

}  // namespace

std::vector<fs::path> outputsFor(const RenderArgs& a, const Scene& scene, size_t sceneCount) {
    std::vector<fs::path> outputs(a.outputs.begin(), a.outputs.end());
    if (outputs.empty()) {
        refuseSceneOutputsOutsideItsFolder(a, scene);
        return scene.outputs;
    }
    if (sceneCount > 1)
        for (const fs::path& o : outputs)
            if (o.string().find("{scene}") == std::string::npos)
                throw InputError(
                    o.string(),
                    "with several scenes every -o needs {scene} (the scene file's name) "
                    "so the scenes do not overwrite each other, e.g. out/{scene}_####.png; "
                    "or leave -o out and use each scene's \"output\"");
    return outputs;
}

std::vector<fs::path> framePaths(const std::vector<fs::path>& patterns, int frame,
                                 const std::string& stem) {
    std::vector<fs::path> paths;
    for (const fs::path& p : patterns) paths.push_back(anim::expandPattern(p, frame, stem));
    return paths;
}

std::string withSceneName(const fs::path& pattern, const std::string& stem) {
    std::string s = pattern.string();
    for (size_t at; (at = s.find("{scene}")) != std::string::npos;) s.replace(at, 7, stem);
    return s;
}

bool allExist(const std::vector<fs::path>& paths) {
    std::error_code ec;
    for (const fs::path& p : paths)
        if (!fs::is_regular_file(p, ec)) return false;
    return !paths.empty();
}

void checkSceneOutputsEarly(const RenderArgs& a, const Scene& scene, size_t sceneCount) {
    const std::vector<fs::path> patterns = outputsFor(a, scene, sceneCount);
    for (const fs::path& p : patterns) anim::checkPattern(p);
    checkOutputs(framePaths(patterns, 0, sceneStem(scene)));
    if (!a.video.empty()) checkWritable(anim::expandPattern(a.video, 0, sceneStem(scene)));
}

std::vector<RunFile> sceneOutputFiles(const RenderArgs& a, const Scene& scene, size_t sceneCount,
                                      int frame) {
    const std::string role =
        a.outputs.empty() ? displayName(scene.sourceFile) + ":/output" : std::string("-o");
    std::vector<RunFile> files;
    for (const fs::path& p : framePaths(outputsFor(a, scene, sceneCount), frame, sceneStem(scene)))
        files.push_back({p, role});
    if (!a.video.empty()) files.push_back({anim::expandPattern(a.video, 0, sceneStem(scene)), "--video"});
    return files;
}

void refuseOverwritingSceneInputs(const RenderArgs& a, const LoadedScene& loaded,
                                  const std::vector<int>& frames, size_t sceneCount) {
    std::vector<RunFile> inputs = sceneInputs(loaded.scene);
    for (size_t i = 0; i < loaded.models.size(); ++i) {
        const std::vector<RunFile> files = modelInputs(loaded.models[i].model, i);
        inputs.insert(inputs.end(), files.begin(), files.end());
    }
    for (int f : frames) refuseOverwritingInputs(sceneOutputFiles(a, loaded.scene, sceneCount, f), inputs);
}

void prepareSceneOutputs(const std::vector<fs::path>& patterns, const std::vector<int>& frames,
                         const std::string& stem) {
    for (const fs::path& p : patterns) {
        if (frames.size() > 1 && !anim::hasFramePlaceholder(p))
            throw InputError(p.string(),
                             "rendering " + std::to_string(frames.size()) +
                                 " frames needs a frame-number pattern in every output name, e.g. "
                                 "frames/helmet_####.png (#### = the zero-padded frame number; "
                                 "%04d also works)");
    }
    if (frames.empty()) return;
    const std::vector<fs::path> first = framePaths(patterns, frames.front(), stem);
    checkOutputs(first);
    for (const fs::path& p : first) createOutputFolder(p);
}

}  // namespace pbr::cli
