// Point-wise properties of the BRDF terms in shaders/shared/brdf.h (compiled as C++ via GLM):
// Fresnel limits and its Karis-approximation error, G in [0,1], the α = roughness² convention,
// reciprocity, and finite values at roughness 0 and at grazing angles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shading/shading_test_util.h"
#include "shared/brdf.h"
#include "shared/ggx_sampling.h"

namespace pbr::shader {
namespace {

using test::isFinite;

// Exact Schlick (thesis eq. 2.8), to measure the spherical-Gaussian form against.
float schlickExact(float f0, float VoH) {
    return f0 + (1.0f - f0) * std::pow(1.0f - VoH, 5.0f);
}

// At v·h = 1 Karis's form leaves (1 − F0)·2^(−5.55473 − 6.98316) = (1 − F0)·1.68e-4 where exact
// Schlick gives F0, so F(1) − F0 is in [0, 1.68e-4]; 2e-4 covers that plus float rounding.
constexpr float kNormalIncidenceTol = 2e-4f;
// Over v·h in [0,1] the two forms differ by at most 3.77e-3·(1 − F0) (at v·h ≈ 0.055, measured on
// a 1e5-point grid in double precision); 4e-3 is that bound plus margin.
constexpr float kKarisMaxError = 4e-3f;

TEST(Fresnel, EqualsF0AtNormalIncidence) {
    for (float f0 : {0.0f, 0.02f, 0.04f, 0.5f, 0.95f, 1.0f}) {
        const vec3 F = F_SchlickSG(vec3(f0), 1.0f);
        EXPECT_GE(F.x, f0 - 1e-7f) << "F0 " << f0;
        EXPECT_LE(F.x - f0, kNormalIncidenceTol * (1.0f - f0) + 1e-7f) << "F0 " << f0;
    }
    // Per-channel: a coloured metal keeps its colour.
    const vec3 F = F_SchlickSG(vec3(1.0f, 0.5f, 0.1f), 1.0f);
    EXPECT_NEAR(F.y, 0.5f, kNormalIncidenceTol);
    EXPECT_NEAR(F.z, 0.1f, kNormalIncidenceTol);
}

TEST(Fresnel, GoesToOneAtGrazingAndDecreasesMonotonically) {
    for (float f0 : {0.04f, 0.5f, 1.0f}) {
        EXPECT_NEAR(F_SchlickSG(vec3(f0), 0.0f).x, 1.0f, 1e-6f);
        float previous = 2.0f;
        for (int i = 0; i <= 1000; ++i) {
            const float F = F_SchlickSG(vec3(f0), float(i) / 1000.0f).x;
            EXPECT_LE(F, previous + 1e-7f) << "v.h " << float(i) / 1000.0f;
            previous = F;
        }
    }
}

TEST(Fresnel, KarisFormIsWithinItsKnownErrorOfExactSchlick) {
    for (float f0 : {0.0f, 0.04f, 0.5f}) {
        float maxError = 0.0f;
        for (int i = 0; i <= 10000; ++i) {
            const float VoH = float(i) / 10000.0f;
            maxError =
                std::max(maxError, std::abs(F_SchlickSG(vec3(f0), VoH).x - schlickExact(f0, VoH)));
        }
        EXPECT_LE(maxError, kKarisMaxError * (1.0f - f0) + 1e-6f) << "F0 " << f0;
        if (f0 == 0.0f) {
            EXPECT_GT(maxError, 3e-3f) << "the approximation error should be visible";
        }
    }
}

TEST(Geometry, SmithTermIsWithinUnitInterval) {
    const float dots[] = {0.0f, 1e-7f, 1e-4f, 0.01f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 0.999f, 1.0f};
    const float roughnesses[] = {0.0f, 1e-3f, 0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f};
    for (float r : roughnesses) {
        for (float k : {kIbl(r * r), kPunctual(r)}) {
            for (float NoL : dots) {
                for (float NoV : dots) {
                    const float G = G_Smith(NoL, NoV, k);
                    ASSERT_TRUE(std::isfinite(G))
                        << "r " << r << " k " << k << " NoL " << NoL << " NoV " << NoV;
                    EXPECT_GE(G, 0.0f);
                    EXPECT_LE(G, 1.0f + 1e-6f);
                }
            }
            EXPECT_NEAR(G1_SchlickGGX(1.0f, k), 1.0f, 1e-6f) << "no masking at normal incidence";
        }
    }
}

TEST(Distribution, PeakFollowsTheGgxFormula) {
    for (float alpha : {0.05f, 0.2f, 0.5f, 1.0f}) {
        EXPECT_NEAR(D_GGX(1.0f, alpha), 1.0f / (kPi * alpha * alpha), 1e-4f / (alpha * alpha));
    }
    EXPECT_NEAR(D_GGX(0.3f, 1.0f), 1.0f / kPi, 1e-6f) << "α = 1 is uniform";
}

// glTF: α = roughness². For a white metal at l = v = n, f = F(1)·D(1, r²)·G/(4·1·1) with G = 1.
TEST(EvalBrdf, UsesAlphaEqualsRoughnessSquared) {
    const vec3 n(0.0f, 0.0f, 1.0f);
    for (float r : {0.3f, 0.5f, 0.8f, 1.0f}) {
        const float expected = F_SchlickSG(vec3(1.0f), 1.0f).x / (4.0f * kPi * r * r * r * r);
        const vec3 f = evalBrdf(n, n, n, vec3(1.0f), 1.0f, r);
        EXPECT_NEAR(f.x, expected, 1e-4f * expected) << "roughness " << r;
    }
}

TEST(EvalBrdf, IsZeroBelowTheHorizon) {
    const vec3 n(0.0f, 0.0f, 1.0f), up = normalize(vec3(0.3f, 0.0f, 1.0f));
    const vec3 below = normalize(vec3(0.3f, 0.0f, -1.0f));
    EXPECT_EQ(evalBrdf(n, below, up, vec3(1.0f), 0.0f, 0.5f), vec3(0.0f));
    EXPECT_EQ(evalBrdf(n, up, below, vec3(1.0f), 0.0f, 0.5f), vec3(0.0f));
}

// Thesis eq. 2.2: f(l, v) = f(v, l). Only float rounding differs (v·h vs l·h).
TEST(EvalBrdf, IsReciprocal) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        const vec3 n = test::randomUnit(rng);
        const vec3 l = test::randomInHemisphere(rng, n), v = test::randomInHemisphere(rng, n);
        const vec3 base(u(rng), u(rng), u(rng));
        const float metallic = u(rng), roughness = std::max(0.02f, u(rng));
        const vec3 a = evalBrdf(n, l, v, base, metallic, roughness);
        const vec3 b = evalBrdf(n, v, l, base, metallic, roughness);
        for (int c = 0; c < 3; ++c) {
            ASSERT_NEAR(a[c], b[c], 1e-5f * std::max(1.0f, std::abs(a[c])))
                << "sample " << i << " roughness " << roughness << " metallic " << metallic;
        }
    }
}

TEST(EdgeCases, NoNanOrInfAtRoughnessZeroAndGrazingAngles) {
    const vec3 n(0.0f, 0.0f, 1.0f);
    const float dots[] = {0.0f, 1e-7f, 1e-4f, 0.5f, 1.0f};
    for (float r : {0.0f, 1e-4f, 0.05f, 1.0f}) {
        for (float m : {0.0f, 1.0f}) {
            for (float NoL : dots) {
                for (float NoV : dots) {
                    // Mirror configuration (h = n), the worst case for a sharp lobe.
                    const vec3 l = test::polarDirection(NoL, 0.0f),
                               v = test::polarDirection(NoV, kPi);
                    const vec3 f = evalBrdf(n, l, v, vec3(0.8f), m, r);
                    ASSERT_TRUE(isFinite(f)) << "r " << r << " NoL " << NoL << " NoV " << NoV;
                    EXPECT_GE(std::min(f.x, std::min(f.y, f.z)), 0.0f);
                }
                // IBL remapping k = α/2 is 0 at roughness 0: G1(0, 0) must not be 0/0.
                EXPECT_TRUE(std::isfinite(G_Smith(NoL, 0.0f, kIbl(r * r))))
                    << "r " << r << " NoL " << NoL;
                EXPECT_TRUE(std::isfinite(G_Smith(NoL, NoL, kIbl(r * r))))
                    << "r " << r << " NoL " << NoL;
            }
        }
        EXPECT_TRUE(std::isfinite(D_GGX(1.0f, r * r))) << "r " << r;
        EXPECT_TRUE(std::isfinite(D_GGX(0.0f, r * r))) << "r " << r;
    }
    // The sampler at α = 0 over the closed unit square (other sequences than Fibonacci reach 1).
    for (float y : {0.0f, 0.5f, 0.99999994f, 1.0f}) {
        const vec3 h = sampleGgxHalfVector(vec2(0.25f, y), 0.0f);
        ASSERT_TRUE(isFinite(h)) << "xi.y " << y;
        EXPECT_NEAR(glm::length(h), 1.0f, 1e-5f);
        EXPECT_GE(h.z, 0.0f);
    }
}

}  // namespace
}  // namespace pbr::shader
