#include "scene/scene_diagnostics.h"

#include <algorithm>

namespace pbr {

namespace {
std::string joinProblems(const std::vector<SceneProblem>& problems) {
    std::string text;
    for (const SceneProblem& p : problems) {
        if (!text.empty()) text += '\n';
        text += p.where + ": " + p.message;
    }
    return text;
}
}  // namespace

SceneError::SceneError(std::vector<SceneProblem> problems)
    : InputError(joinProblems(problems)), problems_(std::move(problems)) {}

bool SceneError::onlyMissingFiles() const {
    return !problems_.empty() && std::all_of(problems_.begin(), problems_.end(),
                                             [](const SceneProblem& p) { return p.missingFile; });
}

void Diagnostics::error(const std::string& pointer, const std::string& message) {
    problems.push_back({where(pointer), withOverrideNote(pointer, message), false});
}

void Diagnostics::missingFile(const std::string& pointer, const std::string& message) {
    problems.push_back({where(pointer), withOverrideNote(pointer, message), true});
}

bool pointerWithin(const std::string& pointer, const std::string& ancestor) {
    return pointer.compare(0, ancestor.size(), ancestor) == 0 &&
           (pointer.size() == ancestor.size() || pointer[ancestor.size()] == '/');
}

std::string Diagnostics::where(const std::string& pointer) const {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it)
        if (pointerWithin(pointer, it->pointer))
            return it->origin + ": " + (pointer.empty() ? "/" : pointer);
    return file + ":" + pointer;
}

// A problem with an object that overrides wrote values into (camera position and target
// coincide after --set camera.position=...) names those overrides.
std::string Diagnostics::withOverrideNote(const std::string& pointer,
                                          const std::string& message) const {
    if (pointer.empty() || pointer == "/") return message;
    std::string inside;
    for (const AppliedOverride& o : overrides)
        if (o.pointer != pointer && pointerWithin(o.pointer, pointer) &&
            inside.find(o.origin) == std::string::npos)
            inside += (inside.empty() ? "" : ", ") + o.origin;
    return inside.empty() ? message : message + " (values set by " + inside + ")";
}

void Diagnostics::throwIfAny() const {
    if (!problems.empty()) throw SceneError(problems);
}

std::string displayName(const std::filesystem::path& sourceFile) {
    return sourceFile.empty() ? std::string("<built-in scene>") : sourceFile.string();
}

std::string childPointer(const std::string& parent, std::string_view key) {
    std::string out = parent + "/";
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string childPointer(const std::string& parent, size_t index) {
    return parent + "/" + std::to_string(index);
}

}  // namespace pbr
