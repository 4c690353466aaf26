// The scene parser's sections, one function per top-level key (internal to the scene module).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_fields.h"

namespace pbr {

struct ParseContext {
    Diagnostics diag;
    std::vector<SearchRoot> roots;
    std::filesystem::path sceneDir;  // absolute; outputs are relative to it
};

// scene_parse_models.cpp
std::vector<ModelDesc> parseModels(ParseContext& ctx, const json& v, const std::string& ptr);
Transform parseTransform(ParseContext& ctx, const json& v, const std::string& ptr);

// scene_parse_lights.cpp
std::vector<LightDesc> parseLights(ParseContext& ctx, const json& v, const std::string& ptr);
EnvironmentDesc parseEnvironment(ParseContext& ctx, const json& v, const std::string& ptr);

// scene_parse.cpp
CameraDesc parseCamera(ParseContext& ctx, const json& v, const std::string& ptr,
                       const std::vector<ModelDesc>& models);
void parseRender(ParseContext& ctx, const json& v, const std::string& ptr, RenderSettings& out);

// Validates a document whose overrides are already applied; problems in values they wrote are
// located by the override (Diagnostics::where).
Scene parseSceneDocument(const json& doc, const std::filesystem::path& sourceFile,
                         const SceneLoadOptions& options,
                         const std::vector<AppliedOverride>& overrides);

// scene_set.cpp: applies options.sets, then options.flags. Throws SceneError naming each override
// that cannot be applied.
std::vector<AppliedOverride> applyOverrides(json& doc, const SceneLoadOptions& options);

// scene_parse_animation.cpp
AnimationDesc parseAnimation(ParseContext& ctx, const json& v, const std::string& ptr,
                             const std::vector<ModelDesc>& models);
// Applies every key of every track to animation.document and validates the result, reporting
// problems at the key's pointer. Call once the rest of the scene is valid.
void validateTracks(ParseContext& ctx, const AnimationDesc& animation, const std::filesystem::path& sourceFile);

// Euler angles in degrees, applied X, then Y, then Z about the fixed world axes (R = Rz·Ry·Rx).
glm::quat eulerXyzDegreesToQuat(const glm::vec3& degrees);

}  // namespace pbr
