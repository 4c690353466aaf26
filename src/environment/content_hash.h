// What an environment's pixels depend on, as a hash: the bytes of its files or its procedural kind
// and colour. The first half of an IBL cache key (ibl_cache.h).
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace pbr {

// Bumped whenever the built-in procedural environments (procedural.cpp) change their radiance, so
// cached pre-computations of the old ones are no longer found.
inline constexpr int kProceduralEnvironmentVersion = 1;

// 40 lowercase hex digits (SHA-1) of: the kind, then for Panorama the panorama file's bytes, for
// CubeFaces the six face files' bytes in order px nx py ny pz nz (each length-prefixed), for
// Uniform the exact bits of the colour, for Studio/Sky kProceduralEnvironmentVersion. Paths,
// rotationDeg and intensity are NOT hashed (a renamed file is the same environment; the shaders
// apply rotation and intensity). Files are read in chunks. Throws InputError naming a file that
// cannot be read, and for a face list that is not six entries.
std::string environmentContentHash(const EnvironmentDesc& env);

}  // namespace pbr
