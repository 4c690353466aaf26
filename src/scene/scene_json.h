// Scene format v1: JSON scene files → pbr::Scene, with strict validation, --set overrides and a
// dump back to JSON. The format is documented in docs/scene-format.md.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"

namespace pbr {

// A command-line flag that stands for a --set (`--tonemap aces` is render.tonemap="aces"), so it
// is validated like the file and named by its flag in messages.
struct FlagOverride {
    std::string flag;        // "--tonemap"
    std::string value;       // its argument as given: "aces"
    std::string assignment;  // the --set it stands for: render.tonemap="aces"
};

struct SceneLoadOptions {
    std::vector<std::filesystem::path> searchPaths;  // --search-path entries, in order
    std::vector<std::string> sets;    // --set PATH=VALUE overrides, applied in order ("--set N")
    std::vector<FlagOverride> flags;  // applied after `sets`, in order
    bool allowExternalPaths = false;  // glTF URIs may leave the model's folder (--allow-external-paths)
};

// Where an override came from, as messages name it: "--set 2 'camera.fov=abc'" (N counts from 1
// among options.sets) or "--tonemap filmic".
std::string setOrigin(size_t index, std::string_view assignment);
std::string flagOrigin(const FlagOverride& flag);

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

// Reads, applies options.sets and options.flags, validates. Throws SceneError; a problem in a value
// an override set is located by the override ("--set 2 'camera.fov=abc': /camera/fov: ...").
Scene loadSceneFile(const std::filesystem::path& file, const SceneLoadOptions& options);

// Validates an already parsed document; `sourceFile` names it in messages and anchors relative
// paths (empty: the current directory). Throws SceneError. options.sets/flags are NOT applied here.
Scene parseScene(const nlohmann::json& doc, const std::filesystem::path& sourceFile,
                 const SceneLoadOptions& options);

// Applies options.sets and options.flags to an existing scene (e.g. defaultScene()): sceneToJson →
// set → parse.
Scene applySetsToScene(const Scene& scene, const SceneLoadOptions& options);

// The fully resolved document (every default written out); parseScene reads it back unchanged.
nlohmann::json sceneToJson(const Scene& scene);

// One --set override, "a.b[2].c=VALUE": VALUE is JSON if it parses as JSON, else a string (but
// text starting with [, { or " must be valid JSON); null removes the key; [+] appends. Creates
// missing objects. Throws InputError naming `origin` (default: "--set 'ASSIGNMENT'"). Returns the
// JSON pointer of the value it set, or nullopt when it removed one.
std::optional<std::string> applySetOverride(nlohmann::json& doc, std::string_view assignment,
                                            const std::string& origin = {});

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
