// Integral properties of the BRDF: ∫ D(h)(n·h) dω = 1 and energy conservation (thesis eq. 2.3)
// ∫ f(l,v)(n·l) dω ≤ 1 over a grid of roughness, F0/metallic and view angles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "shading/shading_test_util.h"
#include "shared/brdf.h"
#include "shared/ggx_sampling.h"

namespace pbr::shader {
namespace {

// ∫_Ω D(h)(n·h) dω_h = 2π ∫_0^{π/2} D(cos θ) cos θ sin θ dθ, midpoint rule in θ. The lobe of the
// smallest α (0.01) is ~0.01 rad wide, so 4e5 steps put ~2500 steps across it.
double integrateNdf(float alpha) {
    const int steps = 400000;
    const double dTheta = (kPi / 2.0) / steps;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        sum += D_GGX(float(std::cos(theta)), alpha) * std::cos(theta) * std::sin(theta);
    }
    return 2.0 * kPi * sum * dTheta;
}

TEST(Distribution, ProjectedAreaIntegratesToOne) {
    for (float alpha : {0.01f, 0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        EXPECT_NEAR(integrateNdf(alpha), 1.0, 1e-3) << "alpha " << alpha;
    }
}

struct Estimate {
    double mean[3] = {0, 0, 0};
    double stderr_[3] = {0, 0, 0};
};

struct Material {
    vec3 base;
    float metallic;
};

// Reflected energy ∫ f(l,v)(n·l) dω_l for n = +Z, estimated by Monte Carlo with a deterministic
// mixture of two samplers (N each): GGX half vectors (pdf_l = D(h)(n·h)/(4 v·h)) for the specular
// lobe and cosine-weighted directions (pdf_l = n·l/π) for the diffuse one. Each sample is weighted
// by f·(n·l)/(½pdf_ggx + ½pdf_cos) (balance heuristic), which stays bounded for both lobes, so the
// standard error σ/√(2N) reported alongside the mean is a trustworthy error bar.
template <typename Brdf>
Estimate reflectedEnergy(Brdf brdf, vec3 v, float alpha, int perTechnique, uint32_t seed) {
    const vec3 n(0.0f, 0.0f, 1.0f);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    double sum[3] = {0, 0, 0}, sumSq[3] = {0, 0, 0};
    const int total = 2 * perTechnique;
    for (int i = 0; i < total; ++i) {
        const vec2 xi(u(rng), u(rng));
        vec3 l;
        if (i < perTechnique) {
            const vec3 h = sampleGgxHalfVector(xi, alpha);
            l = 2.0f * dot(v, h) * h - v;
        } else {  // cosine-weighted: Malley's method
            const float r = std::sqrt(xi.y), phi = 2.0f * kPi * xi.x;
            l = vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - xi.y)));
        }
        const float NoL = dot(n, l);
        if (!(NoL > 0.0f)) continue;  // contributes 0 (sumSq too)
        const vec3 h = normalize(l + v);
        const float VoH = std::max(dot(v, h), 1e-8f);
        const double pdfGgx = double(D_GGX(h.z, alpha)) * h.z / (4.0 * VoH);
        const double pdfCos = NoL / kPi;
        const vec3 f = brdf(n, l, v);
        const double w = NoL / (0.5 * pdfGgx + 0.5 * pdfCos);
        for (int c = 0; c < 3; ++c) {
            const double x = f[c] * w;
            sum[c] += x;
            sumSq[c] += x * x;
        }
    }
    Estimate e;
    for (int c = 0; c < 3; ++c) {
        e.mean[c] = sum[c] / total;
        const double var = std::max(0.0, sumSq[c] / total - e.mean[c] * e.mean[c]);
        e.stderr_[c] = std::sqrt(var / total);
    }
    return e;
}

constexpr int kSamplesPerTechnique = 1 << 17;
constexpr double kSigmas = 4.0;  // "significantly above 1" = more than 4 standard errors

// The estimator must find the full energy of a known BRDF, or a ≤ 1 check would pass vacuously:
// Lambert with albedo 1 reflects exactly 1.
TEST(Energy, EstimatorRecoversLambertExactly) {
    for (float r : {0.05f, 0.5f, 1.0f}) {
        for (float NoV : {1.0f, 0.5f, 0.05f}) {
            const vec3 v = test::polarDirection(NoV, 0.0f);
            const auto lambert = [](vec3, vec3, vec3) { return vec3(1.0f / kPi); };
            const Estimate e = reflectedEnergy(lambert, v, r * r, kSamplesPerTechnique, 7);
            EXPECT_NEAR(e.mean[0], 1.0, kSigmas * e.stderr_[0] + 1e-6)
                << "r " << r << " NoV " << NoV;
            EXPECT_LT(e.stderr_[0], 2e-3) << "error bar too wide to be a useful test";
        }
    }
}

TEST(Energy, ReflectedEnergyNeverExceedsOne) {
    const float roughnesses[] = {0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f};
    const Material materials[] = {
        {vec3(1.0f), 0.0f},              // white dielectric (F0 = 0.04)
        {vec3(1.0f), 1.0f},              // white metal (F0 = 1): the most specular energy
        {vec3(1.0f, 0.8f, 0.5f), 0.5f},  // coloured half-metal
        {vec3(0.0f), 0.0f},              // black dielectric: specular only, F0 = 0.04
    };
    const float viewCosines[] = {1.0f, 0.8f, 0.5f, 0.2f, 0.05f, 0.01f};
    double worst = 0.0, worstErr = 0.0;
    uint32_t seed = 1;
    for (float r : roughnesses) {
        for (const Material& m : materials) {
            for (float NoV : viewCosines) {
                const vec3 v = test::polarDirection(NoV, 0.3f);
                const auto brdf = [&](vec3 n, vec3 l, vec3 vv) {
                    return evalBrdf(n, l, vv, m.base, m.metallic, r);
                };
                const Estimate e = reflectedEnergy(brdf, v, r * r, kSamplesPerTechnique, seed++);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_LE(e.mean[c], 1.0 + kSigmas * e.stderr_[c])
                        << "r " << r << " metallic " << m.metallic << " base[" << c << "] "
                        << m.base[c] << " NoV " << NoV << " energy " << e.mean[c] << " ± "
                        << e.stderr_[c];
                    EXPECT_GE(e.mean[c], 0.0);
                    if (e.mean[c] > worst) {
                        worst = e.mean[c];
                        worstErr = e.stderr_[c];
                    }
                }
            }
        }
    }
    std::printf("largest reflected energy: %.5f ± %.5f (1σ)\n", worst, worstErr);
}

// The power of the check above: the thesis's kD = 1 − F(v·h) diffuse (diffuseBrdf) plus the same
// specular lobe reflects ~1.09 for a smooth white dielectric at n·v = 0.2 — the bug this test
// found in evalBrdf, which now uses diffuseBrdfCoupled.
TEST(Energy, ThesisDiffuseWeightingIsDetectedAsExceedingOne) {
    const float r = 0.05f, alpha = r * r;
    const vec3 v = test::polarDirection(0.2f, 0.0f);
    const auto thesis = [&](vec3 n, vec3 l, vec3 vv) {
        const vec3 h = normalize(l + vv);
        const float NoL = dot(n, l), NoV = dot(n, vv);
        const vec3 F = F_SchlickSG(vec3(0.04f), dot(vv, h));
        const float D = D_GGX(dot(n, h), alpha), G = G_Smith(NoL, NoV, kPunctual(r));
        return diffuseBrdf(vec3(1.0f), F, 0.0f) + specularBrdf(F, D, G, NoL, NoV);
    };
    const Estimate e = reflectedEnergy(thesis, v, alpha, kSamplesPerTechnique, 11);
    EXPECT_GT(e.mean[0], 1.0 + kSigmas * e.stderr_[0]);
}

// diffuseBrdfCoupled is normalised so its albedo is (1 − F(n·v))(1 − metallic)·baseColor.
TEST(Energy, CoupledDiffuseAlbedoIsOneMinusFresnel) {
    const vec3 base(1.0f, 0.5f, 0.25f), f0 = baseF0(base, 0.3f);
    for (float NoV : {1.0f, 0.5f, 0.1f, 0.01f}) {
        const auto diffuse = [&](vec3 n, vec3 l, vec3 v) {
            return diffuseBrdfCoupled(base, f0, 0.3f, dot(n, l), dot(n, v));
        };
        const Estimate e = reflectedEnergy(diffuse, test::polarDirection(NoV, 0.0f), 0.25f,
                                           kSamplesPerTechnique, 21);
        const vec3 expected = (vec3(1.0f) - F_SchlickSG(f0, NoV)) * 0.7f * base;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(e.mean[c], expected[c], kSigmas * e.stderr_[c] + 1e-5)
                << "NoV " << NoV << " c " << c;
        }
    }
}

}  // namespace
}  // namespace pbr::shader
