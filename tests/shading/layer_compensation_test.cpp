// White furnaces of the layers with multiple-scattering compensation (shaders/shared/
// material_layers.h, iridescence.h): the coat's lobe gets it back like the base's, and what the
// coat passes on is 1 − its compensated albedo; an iridescent film replaces the base's Fresnel and
// the layering still never reflects more than arrives. Every albedo is integrated here, over the
// same lobes the lights see (punctual k), independently of the device's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shading/shading_test_util.h"
#include "shared/iridescence.h"
#include "shared/material_layers.h"

namespace pbr::shader {
namespace {

using test::polarDirection;

const vec3 kCompensationNormal(0.0f, 0.0f, 1.0f);

// A white metal, or a black base that reflects nothing (specular weight 0), under no layer.
LayeredSurface compensationTestSurface(float baseColor, float metallic, float roughness,
                                       float specularWeight) {
    LayeredSurface s{};
    s.baseColor = vec3(baseColor);
    s.metallic = metallic;
    s.roughness = roughness;
    s.specularWeight = specularWeight;
    s.f0 = layeredF0(s.baseColor, metallic, dielectricF0(1.5f, vec3(1.0f)), specularWeight);
    s.f90 = layeredF90(metallic, specularWeight);
    s.specularCompensation = vec3(1.0f);
    s.n = kCompensationNormal;
    s.clearcoatNormal = kCompensationNormal;
    s.clearcoatCompensation = 1.0f;
    return s;
}

// ∫ g(l) dω over the upper hemisphere, midpoint rule in (θ, φ); 512 × 128 cells resolve GGX at
// roughness 0.3 and up.
template <class F>
double integrateUpperHemisphere(F g) {
    const int thetaSteps = 512, phiSteps = 128;
    const double dTheta = 0.5 * kPi / thetaSteps, dPhi = 2.0 * kPi / phiSteps;
    double sum = 0.0;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        for (int j = 0; j < phiSteps; ++j)
            sum += g(polarDirection(float(std::cos(theta)), float((j + 0.5) * dPhi))) *
                   std::sin(theta);
    }
    return sum * dTheta * dPhi;
}

// What a surface sends toward v in a white furnace (channel c of every lobe).
double whiteFurnaceOut(const LayeredSurface& s, vec3 v, int c = 0) {
    return integrateUpperHemisphere([&](vec3 l) {
        const LayerReflectance r = layeredReflectance(s, l, v, 0.0f);
        return double(r.diffuse[c] + r.specular[c] + r.sheen[c] + r.coat[c]);
    });
}

// Ess: the single-scattering GGX lobe with F = 1 (a white metal's), which the compensation divides
// by.
double lobeEss(float NoV, float roughness) {
    return whiteFurnaceOut(compensationTestSurface(1.0f, 1.0f, roughness, 1.0f),
                           polarDirection(NoV, 0.0f));
}

// E_coat: the coat's own single-scattering albedo (F0 0.04) over a base that reflects nothing.
double coatAlbedoOverBlack(float NoV, float roughness) {
    LayeredSurface s = compensationTestSurface(0.0f, 0.0f, 0.5f, 0.0f);
    s.clearcoat = 1.0f;
    s.clearcoatRoughness = roughness;
    return whiteFurnaceOut(s, polarDirection(NoV, 0.0f));
}

TEST(LayerCompensation, FullCoatOverBlackReflectsItsCompensatedAlbedo) {
    // Kulla-Conty with F0 0.04: E·(1 + 0.04·(1/Ess − 1)), both albedos from this file's
    // integration.
    for (float roughness : {0.3f, 0.7f, 1.0f})
        for (float cosV : {0.2f, 0.6f, 1.0f}) {
            const double ess = lobeEss(cosV, roughness),
                         single = coatAlbedoOverBlack(cosV, roughness);
            const double expected = single * (1.0 + 0.04 * (1.0 / ess - 1.0));
            LayeredSurface s = compensationTestSurface(0.0f, 0.0f, 0.5f, 0.0f);
            s.clearcoat = 1.0f;
            s.clearcoatRoughness = roughness;
            s.clearcoatAlbedoV = float(single);
            s.clearcoatCompensation = energyCompensation(vec3(kClearcoatF0), float(ess)).x;
            const double got = whiteFurnaceOut(s, polarDirection(cosV, 0.0f));
            EXPECT_NEAR(got, expected, 1e-5 + 1e-4 * expected)
                << "roughness " << roughness << " n·v " << cosV;
            EXPECT_GT(got, single + 0.2 * (expected - single)) << "the compensation is applied";
        }
}

TEST(LayerCompensation, CoatOverWhiteMetalNeverReflectsMoreThanOne) {
    // A compensated white metal reflects 1; a full compensated coat over it must keep the total at
    // 1: the coat reflects E·c and passes on exactly 1 − E·c. Passing on 1 − E (the
    // single-scattering albedo) would create E·(c − 1): 1.0037 at coat roughness 1 seen at n·v
    // 0.15.
    double worst = 0.0;
    for (float coatRoughness : {0.5f, 1.0f})
        for (float cosV : {0.15f, 0.4f, 0.9f}) {
            const vec3 v = polarDirection(cosV, 0.0f);
            LayeredSurface s = compensationTestSurface(1.0f, 1.0f, 0.5f, 1.0f);
            s.specularCompensation = energyCompensation(s.f0, float(lobeEss(cosV, 0.5f)));
            s.clearcoat = 1.0f;
            s.clearcoatRoughness = coatRoughness;
            s.clearcoatAlbedoV = float(coatAlbedoOverBlack(cosV, coatRoughness));
            s.clearcoatCompensation =
                energyCompensation(vec3(kClearcoatF0), float(lobeEss(cosV, coatRoughness))).x;
            const double out = whiteFurnaceOut(s, v);
            worst = std::max(worst, out);
            EXPECT_NEAR(out, 1.0, 3e-4) << "coat roughness " << coatRoughness << " n·v " << cosV;
        }
    std::printf("coat over white metal: brightest %.5f\n", worst);
}

TEST(LayerCompensation, IridescentWhiteFurnaceNeverReflectsMoreThanOne) {
    // KHR_materials_iridescence over a white dielectric and a white metal, compensated with the
    // film's Fresnel as F0: the film's F_film·Ess·c ≤ F_film and the diffuse keeps 1 − max(F_film).
    // (Diffuse under the film keeping the core's 1 − F instead reflects up to 1.19 here.)
    double worst = 0.0;
    for (float metallic : {0.0f, 1.0f})
        for (float filmIor : {1.3f, 2.0f})
            for (float thickness : {250.0f, 450.0f, 700.0f})
                for (float factor : {0.5f, 1.0f})
                    for (float cosV : {0.3f, 0.9f}) {
                        const vec3 v = polarDirection(cosV, 0.0f);
                        LayeredSurface s = compensationTestSurface(1.0f, metallic, 0.4f, 1.0f);
                        s.iridescence = factor;
                        s.iridescenceFresnel =
                            iridescentFresnel(filmIor, cosV, thickness, s.f0, s.f90);
                        s.specularCompensation = energyCompensation(
                            mix(s.f0, s.iridescenceFresnel, factor), float(lobeEss(cosV, 0.4f)));
                        for (int c = 0; c < 3; ++c) {
                            const double out = whiteFurnaceOut(s, v, c);
                            worst = std::max(worst, out);
                            EXPECT_LE(out, 1.0 + 1e-3)
                                << "metallic " << metallic << " film IOR " << filmIor
                                << " thickness " << thickness << " factor " << factor << " n·v "
                                << cosV << " channel " << c;
                            EXPECT_GE(out, 0.3);
                        }
                    }
    std::printf("iridescent white furnace: brightest %.4f\n", worst);
}

}  // namespace
}  // namespace pbr::shader
