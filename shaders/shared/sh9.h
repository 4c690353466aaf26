// Nine-coefficient real spherical harmonics (bands 0–2) and the clamped-cosine convolution that
// turns radiance coefficients into irradiance (Ramamoorthi & Hanrahan 2001). One definition for
// the CPU projection (src/environment/sh.cpp) and the shader's lookup (ibl.glsl).
// Order (l, m) = (0,0), (1,−1), (1,0), (1,1), (2,−2), (2,−1), (2,0), (2,1), (2,2).
#ifndef PBR_SH9_H
#define PBR_SH9_H

#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_CONST int kShCount = 9;

// Y_i(d) for unit d.
PBR_FN float shBasis(int i, vec3 d) {
    if (i == 0) return 0.282095f;
    if (i == 1) return 0.488603f * d.y;
    if (i == 2) return 0.488603f * d.z;
    if (i == 3) return 0.488603f * d.x;
    if (i == 4) return 1.092548f * d.x * d.y;
    if (i == 5) return 1.092548f * d.y * d.z;
    if (i == 6) return 0.315392f * (3.0f * d.z * d.z - 1.0f);
    if (i == 7) return 1.092548f * d.x * d.z;
    return 0.546274f * (d.x * d.x - d.y * d.y);
}

// Â_l / π of the clamped cosine kernel: 1, 2/3, 1/4 for bands 0, 1, 2. Multiplying radiance
// coefficients by it gives coefficients of E(n)/π, the radiance of a white Lambertian surface.
PBR_FN float shCosineBand(int i) { return i == 0 ? 1.0f : i < 4 ? 2.0f / 3.0f : 0.25f; }

PBR_END

#endif
