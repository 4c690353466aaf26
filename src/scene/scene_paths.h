// Where relative paths in a scene file are looked for, in order: the scene file's folder, each
// --search-path, each PBRENDER_SEARCH_PATH entry, then the asset root.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_json.h"

namespace pbr {

struct SearchRoot {
    std::filesystem::path dir;  // absolute
    std::string label;          // "scene folder", "--search-path", ...
};

// Roots in lookup order. A scene with no source file uses the current directory as its folder.
std::vector<SearchRoot> searchRoots(const std::filesystem::path& sourceFile,
                                    const SceneLoadOptions& options);

// PBRENDER_ASSET_ROOT if set and non-empty, else the compiled-in PBRENDER_DEFAULT_ASSET_ROOT.
std::filesystem::path assetRoot();
bool assetRootFromEnvironment();  // PBRENDER_ASSET_ROOT is set (and not empty)

// The entries of PBRENDER_SEARCH_PATH (colon-separated), in order.
std::vector<std::filesystem::path> environmentSearchPath();

enum class PathKind { File, Directory };

struct ResolvedPath {
    std::optional<std::filesystem::path> path;  // absolute, normalised; nullopt if not found
    std::vector<std::string> lookedIn;          // "CANDIDATE (LABEL)" for each place tried
    // The first candidate that exists but is of the wrong kind: "/x/a is a directory".
    std::string wrongKind;
};

ResolvedPath resolvePath(const std::vector<SearchRoot>& roots, const std::string& given,
                         PathKind kind);

// "file 'x' not found; looked in: a (scene folder), b (asset root) (the asset root is
// $PBRENDER_ASSET_ROOT, ...)": which variable moves the asset root is said whenever it was tried.
std::string notFoundMessage(const std::string& given, PathKind kind, const ResolvedPath& r);

// The six faces of a cube map folder in +X −X +Y −Y +Z −Z order: image files whose stem (or one
// '_'/'-'-separated word of it, case-insensitive) is px/nx/py/ny/pz/nz, posx/negx/..., or
// right/left/top/bottom/front/back. On failure returns nullopt and sets `problem` (what is missing
// or ambiguous). The one face-name resolver: the environment module uses it too.
std::optional<std::vector<std::filesystem::path>> findCubeFaces(
    const std::filesystem::path& folder, std::string& problem);

// Absolute, lexically normalised.
std::filesystem::path absoluteNormal(const std::filesystem::path& p);

}  // namespace pbr
