// Scene format v1: JSON scene files → pbr::Scene, with strict validation, --set overrides and a
// dump back to JSON. The format is documented in docs/scene-format.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/scene.h"

namespace pbr {

struct SceneLoadOptions {
    std::vector<std::filesystem::path> searchPaths;  // --search-path entries, in order
    std::vector<std::string> sets;                   // --set PATH=VALUE overrides, applied in order
};

// One problem in a scene document. `where` is "FILE:/json/pointer" or "FILE:LINE:COL".
struct SceneProblem {
    std::string where;
    std::string message;
    bool missingFile = false;  // a referenced file was not found (lets tests skip absent assets)
};

// Every problem found in one pass; what() has one "WHERE: message" line per problem.
class SceneError : public InputError {
public:
    explicit SceneError(std::vector<SceneProblem> problems);
    const std::vector<SceneProblem>& problems() const { return problems_; }
    bool onlyMissingFiles() const;

private:
    std::vector<SceneProblem> problems_;
};

// Reads, applies options.sets, validates. Throws SceneError.
Scene loadSceneFile(const std::filesystem::path& file, const SceneLoadOptions& options);

// Validates an already parsed document; `sourceFile` names it in messages and anchors relative
// paths (empty: the current directory). Throws SceneError. options.sets are NOT applied here.
Scene parseScene(const nlohmann::json& doc, const std::filesystem::path& sourceFile,
                 const SceneLoadOptions& options);

// Applies options.sets to an existing scene (e.g. defaultScene()): sceneToJson → set → parse.
Scene applySetsToScene(const Scene& scene, const SceneLoadOptions& options);

// The fully resolved document (every default written out); parseScene reads it back unchanged.
nlohmann::json sceneToJson(const Scene& scene);

// One --set override, "a.b[2].c=VALUE": VALUE is JSON if it parses as JSON, else a string; null
// removes the key; [+] appends. Creates missing objects. Throws InputError naming the assignment.
void applySetOverride(nlohmann::json& doc, std::string_view assignment);

// A track key's value as the JSON the track's path receives (a number or an array).
nlohmann::json trackValueJson(const TrackDesc& track, const std::vector<float>& value);

// The material name that addresses every material of a model: "materials": {"*": {...}}.
inline constexpr const char* kAllMaterials = "*";

// Applies a model's material overrides (by name or index, "*" = all) and loads replacement
// textures. Throws InputError naming the override's JSON pointer and listing the model's materials.
void applyMaterialOverrides(Model& model, const std::vector<MaterialOverride>& overrides,
                            const std::filesystem::path& sceneFile);

// Only the numeric/enum factors of the overrides, no textures: what an animation frame changes.
void applyMaterialFactors(Model& model, const std::vector<MaterialOverride>& overrides,
                          const std::filesystem::path& sceneFile);

}  // namespace pbr
