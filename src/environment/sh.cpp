#include "environment/sh.h"

#include <algorithm>

#include "environment/cubemap.h"
#include "shared/sh9.h"

namespace pbr {

void shBasis(glm::vec3 d, float out[9]) {
    for (int i = 0; i < shader::kShCount; ++i) out[i] = shader::shBasis(i, d);
}

ShIrradiance projectSh9(const Cubemap& cube, int level) {
    const int s = cubeLevelSize(cube, level);
    double acc[9][3] = {};
    for (int face = 0; face < 6; ++face) {
        for (int y = 0; y < s; ++y) {
            for (int x = 0; x < s; ++x) {
                const glm::vec3 d =
                    cubeDirection(face, (float(x) + 0.5f) / float(s), (float(y) + 0.5f) / float(s));
                const double w = texelSolidAngle(s, x, y);
                const float* t = cubeTexel(cube, level, face, x, y);
                float basis[9];
                shBasis(d, basis);
                for (int i = 0; i < 9; ++i) {
                    for (int c = 0; c < 3; ++c) acc[i][c] += double(t[c]) * basis[i] * w;
                }
            }
        }
    }
    ShIrradiance sh;
    for (int i = 0; i < 9; ++i)
        sh.coeffs[i] = glm::vec3(float(acc[i][0]), float(acc[i][1]), float(acc[i][2]));
    return sh;
}

glm::vec3 shIrradiance(const ShIrradiance& sh, glm::vec3 n) {
    glm::vec3 e(0.0f);
    for (int i = 0; i < shader::kShCount; ++i)
        e += sh.coeffs[i] * (shader::shCosineBand(i) * shader::shBasis(i, n));
    return glm::max(e, glm::vec3(0.0f));
}

}  // namespace pbr
