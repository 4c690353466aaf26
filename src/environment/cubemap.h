// A float RGBA cube map with a full mip chain: the Vulkan face convention, texel geometry, mips,
// and building one from a scene's EnvironmentDesc. The module's entry header (brings in sh.h too).
#pragma once

#include <algorithm>
#include <glm/glm.hpp>
#include <vector>

#include "core/mip_levels.h"
#include "environment/sh.h"
#include "scene/scene.h"

namespace pbr {

// Faces in Vulkan layer order.
enum CubeFace : int { kFacePosX, kFaceNegX, kFacePosY, kFaceNegY, kFacePosZ, kFaceNegZ };

// Level m holds 6 faces × s×s texels × RGBA floats, face-major, s = max(1, size >> m). Each face is
// row-major, rows top to bottom: texel (x, y) has u = (x + ½)/s, v = (y + ½)/s (Vulkan spec,
// "Cube Map Face Selection": u = s_c, v = t_c of the face's table row).
struct Cubemap {
    int size = 0;
    int mipCount = 0;
    std::vector<std::vector<float>> levels;
};

inline int cubeLevelSize(const Cubemap& cube, int level) {
    return std::max(1, cube.size >> level);
}

// A cube with level 0 allocated (zeros, alpha 1) and mipCount = 1.
Cubemap makeCubemap(int size);

float* cubeTexel(Cubemap& cube, int level, int face, int x, int y);
const float* cubeTexel(const Cubemap& cube, int level, int face, int x, int y);

// Face coordinates (u, v in [0,1]) → unit direction, and the inverse (major axis = largest
// |component|, ties broken toward X, then Y).
glm::vec3 cubeDirection(int face, float u, float v);
void cubeFaceUv(glm::vec3 dir, int& face, float& u, float& v);

// Solid angle of texel (x, y) on a face of size² texels; the 6·size² texels sum to 4π.
double texelSolidAngle(int size, int x, int y);

// Rebuilds levels 1.. from level 0 with a 2×2 box filter per face, down to 1×1 (idempotent).
void generateMips(Cubemap& cube);

// The texel of `level` that contains direction dir (no filtering): for tests and diagnostics.
glm::vec3 cubeLookupNearest(const Cubemap& cube, int level, glm::vec3 dir);

// Any EnvironmentKind at faceSize² per face, with the full mip chain. The rotation and intensity of
// `env` are NOT applied (the shaders apply them). Throws InputError for unusable files.
Cubemap buildEnvironmentCubemap(const EnvironmentDesc& env, int faceSize);

}  // namespace pbr
