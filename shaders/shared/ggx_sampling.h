// GGX importance sampling, shared by every integrator of the GGX lobe: the importance-sampled IBL
// (ibl.glsl), split-sum prefiltering (prefilter.comp), the BRDF table (brdf_lut.comp) and the CPU
// tests. The thesis's sequence (its Algorithm 3) with filtered importance sampling (Colbert &
// Křivánek 2007).
#ifndef PBR_GGX_SAMPLING_H
#define PBR_GGX_SAMPLING_H

#include "shared/brdf.h"
#include "shared/constants.h"
#include "shared/glsl_compat.h"

PBR_BEGIN

// Golden-ratio / Fibonacci low-discrepancy point i of n in [0,1)² (Martin Roberts), as the thesis.
// x = (i + 1)·φ mod 1 in 32-bit fixed point: unsigned multiplication wraps modulo 2^32 exactly, so
// x keeps full precision at any i (a float product quantises it above ~32k samples).
// φ·2^32 = 2654435769.49723: the integer part multiplies, the 0.49723 ulps per step are added.
PBR_FN vec2 fibonacciPoint(uint i, uint n) {
    uint k = i + 1u;
    uint fixedPoint = k * 2654435769u + uint(float(k) * 0.49723f);
    return vec2(float(fixedPoint >> 8u) * 5.9604645e-8f, (float(i) + 0.5f) / float(n));  // top 24 bits / 2^24
}

// GGX importance sample: a half vector around +Z (tangent space) with pdf D(h)(n·h).
// α² is clamped as in D_GGX, so pdf and sampler agree and ξ.y = 1 at α = 0 is not 0/0.
PBR_FN vec3 sampleGgxHalfVector(vec2 xi, float alpha) {
    float a2 = max(alpha * alpha, 1e-7f);
    float phi = 2.0f * kPi * xi.x;
    float cosTheta = sqrt((1.0f - xi.y) / (1.0f + (a2 - 1.0f) * xi.y));
    float sinTheta = sqrt(max(1.0f - cosTheta * cosTheta, 0.0f));
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// An orthonormal basis around n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
PBR_FN mat3 basisAround(vec3 n) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    vec3 t = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
    vec3 bt = vec3(b, s + n.y * n.y * a, -n.y);
    return mat3(t, bt, n);
}

// One sample of the GGX lobe about basis[2] (the normal) for view v: half vector h, reflected
// light direction l and the pdf of l per solid angle, D(n·h)(n·h) / (4 v·h).
struct GgxSample {
    vec3 h;
    vec3 l;
    float NoL;  // may be ≤ 0: below the horizon, the caller skips it
    float VoH;  // may be ≤ 0 likewise
    float NoH;  // ≥ kMinDot
    float pdf;
};

PBR_FN GgxSample ggxSample(uint i, uint count, float alpha, mat3 basis, vec3 v) {
    GgxSample s;
    s.h = basis * sampleGgxHalfVector(fibonacciPoint(i, count), alpha);
    s.VoH = dot(v, s.h);
    s.l = 2.0f * s.VoH * s.h - v;
    s.NoL = dot(basis[2], s.l);
    s.NoH = max(dot(basis[2], s.h), kMinDot);
    s.pdf = D_GGX(s.NoH, alpha) * s.NoH / (4.0f * max(s.VoH, kMinDot));
    return s;
}

// Filtered importance sampling: the mip of a cube with faceSize² texels on level 0 whose texel
// solid angle matches the solid angle one of `count` samples of density `pdf` stands for (+1: the
// bias Colbert & Křivánek recommend against under-filtering).
PBR_FN float filteredLod(float pdf, uint count, float faceSize, float mipCount) {
    float texelSolidAngle = 4.0f * kPi / (6.0f * faceSize * faceSize);
    float sampleSolidAngle = 1.0f / (float(count) * pdf);
    return clamp(0.5f * log2(sampleSolidAngle / texelSolidAngle) + 1.0f, 0.0f, mipCount - 1.0f);
}

// Split-sum prefiltered cube: mip m of `levels` holds roughness 1 − √(1 − m/(levels − 1)), and a
// roughness r is read at mip (levels − 1)·r(2 − r) (Filament's mapping). Its steps are finest at low
// roughness, where the lobe changes fastest: with 6 levels they hold 0, 0.11, 0.23, 0.37, 0.55, 1
// (a linear mapping's 0, 0.2, … read roughness 0.1 as half mirror, half 0.2).
PBR_FN float prefilterLevelRoughness(float level, float levels) {
    return levels > 1.0f ? 1.0f - sqrt(max(1.0f - level / (levels - 1.0f), 0.0f)) : 0.0f;
}
PBR_FN float prefilterLevelFor(float roughness, float levels) {
    return (levels - 1.0f) * roughness * (2.0f - roughness);
}

PBR_END

#endif
