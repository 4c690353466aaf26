#include "environment/cubemap.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "shared/cube_directions.h"

namespace pbr {

Cubemap makeCubemap(int size) {
    PBR_CHECK(size >= 1, "cube face size " + std::to_string(size));
    Cubemap cube;
    cube.size = size;
    cube.mipCount = 1;
    cube.levels.emplace_back(size_t(6) * size * size * 4, 0.0f);
    for (size_t i = 3; i < cube.levels[0].size(); i += 4) cube.levels[0][i] = 1.0f;
    return cube;
}

float* cubeTexel(Cubemap& cube, int level, int face, int x, int y) {
    const size_t s = size_t(cubeLevelSize(cube, level));
    return cube.levels[size_t(level)].data() + ((size_t(face) * s + size_t(y)) * s + size_t(x)) * 4;
}

const float* cubeTexel(const Cubemap& cube, int level, int face, int x, int y) {
    const size_t s = size_t(cubeLevelSize(cube, level));
    return cube.levels[size_t(level)].data() + ((size_t(face) * s + size_t(y)) * s + size_t(x)) * 4;
}

glm::vec3 cubeDirection(int face, float u, float v) {
    return shader::cubeDirection(face, glm::vec2(u, v));
}

void cubeFaceUv(glm::vec3 d, int& face, float& u, float& v) {
    const glm::vec3 a = glm::abs(d);
    float ma, sc, tc;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0f ? kFacePosX : kFaceNegX;
        ma = a.x;
        sc = d.x >= 0.0f ? -d.z : d.z;
        tc = -d.y;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0f ? kFacePosY : kFaceNegY;
        ma = a.y;
        sc = d.x;
        tc = d.y >= 0.0f ? d.z : -d.z;
    } else {
        face = d.z >= 0.0f ? kFacePosZ : kFaceNegZ;
        ma = a.z;
        sc = d.z >= 0.0f ? d.x : -d.x;
        tc = -d.y;
    }
    if (!(ma > 0.0f)) {  // zero or NaN direction: any valid answer beats NaN
        face = kFacePosX;
        u = v = 0.5f;
        return;
    }
    u = 0.5f * (sc / ma + 1.0f);
    v = 0.5f * (tc / ma + 1.0f);
}

namespace {
// Signed solid angle of the face rectangle from (0,0) to (a,b) on the plane at distance 1.
double areaElement(double a, double b) {
    return std::atan2(a * b, std::sqrt(a * a + b * b + 1.0));
}
}  // namespace

double texelSolidAngle(int size, int x, int y) {
    const double x0 = 2.0 * x / size - 1.0, x1 = 2.0 * (x + 1) / size - 1.0;
    const double y0 = 2.0 * y / size - 1.0, y1 = 2.0 * (y + 1) / size - 1.0;
    return areaElement(x0, y0) - areaElement(x0, y1) - areaElement(x1, y0) + areaElement(x1, y1);
}

void generateMips(Cubemap& cube) {
    PBR_CHECK(!cube.levels.empty() && cube.size >= 1, "generateMips on an empty cube map");
    cube.mipCount = fullMipCount(cube.size);
    cube.levels.resize(size_t(cube.mipCount));
    for (int m = 1; m < cube.mipCount; ++m) {
        const int p = cubeLevelSize(cube, m - 1), q = cubeLevelSize(cube, m);
        cube.levels[size_t(m)].assign(size_t(6) * q * q * 4, 0.0f);
        for (int face = 0; face < 6; ++face) {
            for (int y = 0; y < q; ++y) {
                for (int x = 0; x < q; ++x) {
                    float* dst = cubeTexel(cube, m, face, x, y);
                    for (int j = 0; j < 2; ++j) {
                        for (int i = 0; i < 2;
                             ++i) {  // odd sizes: clamp, the last row/column is dropped
                            const float* src =
                                cubeTexel(cube, m - 1, face, std::min(2 * x + i, p - 1),
                                          std::min(2 * y + j, p - 1));
                            for (int c = 0; c < 4; ++c) dst[c] += 0.25f * src[c];
                        }
                    }
                }
            }
        }
    }
}

glm::vec3 cubeLookupNearest(const Cubemap& cube, int level, glm::vec3 dir) {
    int face;
    float u, v;
    cubeFaceUv(dir, face, u, v);
    const int s = cubeLevelSize(cube, level);
    const int x = std::clamp(int(u * float(s)), 0, s - 1),
              y = std::clamp(int(v * float(s)), 0, s - 1);
    const float* t = cubeTexel(cube, level, face, x, y);
    return {t[0], t[1], t[2]};
}

}  // namespace pbr
