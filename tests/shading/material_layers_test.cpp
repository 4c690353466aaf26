// The KHR_materials_* layers of shaders/shared/material_layers.h against closed forms and the
// extensions' own rules: IOR 1.5 is the core's F0 0.04; a clearcoat factor 0 or a sheen colour 0
// leaves the core material bit for bit; the layering never reflects more than it receives in a
// white furnace, with each layer's albedo integrated here, independently of the device's table.
#include "shared/material_layers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "reference/reference_brdf.h"
#include "shading/shading_test_util.h"
#include "shared/iridescence.h"

namespace pbr::shader {
namespace {

using test::polarDirection;

const vec3 kN(0.0f, 0.0f, 1.0f);

// A core metallic-roughness material as LayeredSurface: no coat, no sheen, IOR 1.5, specular 1.
LayeredSurface coreSurface(vec3 baseColor, float metallic, float roughness) {
    LayeredSurface s{};
    s.baseColor = baseColor;
    s.metallic = metallic;
    s.roughness = roughness;
    s.specularWeight = 1.0f;
    s.f0 = layeredF0(baseColor, metallic, dielectricF0(1.5f, vec3(1.0f)), 1.0f);
    s.f90 = layeredF90(metallic, 1.0f);
    s.specularCompensation = vec3(1.0f);
    s.n = kN;
    s.sheenColor = vec3(0.0f);
    s.clearcoatNormal = kN;
    s.clearcoatCompensation = 1.0f;
    return s;
}

vec3 total(const LayerReflectance& r) { return r.diffuse + r.specular + r.sheen + r.coat; }

// ∫ over the sphere of directions l of g(l) dω, midpoint rule in (θ, φ). The upper hemisphere
// holds every lobe here (all normals are +Z); 512 × 256 cells resolve the narrowest lobe used
// (GGX at roughness 0.2, α = 0.04, ~2° wide against cells of 0.18° × 0.7°).
template <class F>
double integrateHemisphere(F g, int thetaSteps = 512, int phiSteps = 256) {
    const double dTheta = 0.5 * kPi / thetaSteps, dPhi = 2.0 * kPi / phiSteps;
    double sum = 0.0;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        for (int j = 0; j < phiSteps; ++j) {
            const vec3 l = polarDirection(float(std::cos(theta)), float((j + 0.5) * dPhi));
            sum += g(l) * std::sin(theta);
        }
    }
    return sum * dTheta * dPhi;
}

// E_coat(n·v) with the coat's own (punctual) lobe, as a light sees it.
double coatAlbedo(float NoV, float roughness) {
    const vec3 v = polarDirection(NoV, 0.0f);
    return integrateHemisphere([&](vec3 l) { return double(clearcoatBrdf(kN, l, v, roughness)) * l.z; });
}

TEST(MaterialLayers, Ior15IsTheCoreF0) {
    EXPECT_NEAR(iorF0(1.5f), 0.04f, 1e-8f);
    // ((1.33 − 1)/(1.33 + 1))² for water; the extension's special value 0 is a mirror.
    EXPECT_NEAR(iorF0(1.33f), 0.0200585f, 1e-6f);
    EXPECT_FLOAT_EQ(iorF0(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(dielectricF0(1.5f, vec3(30.0f)).x, 1.0f);  // min(F0·colour, 1)
    for (float metallic : {0.0f, 0.5f, 1.0f})
        for (float roughness : {0.1f, 0.5f, 1.0f})
            for (float cosV : {0.2f, 0.7f, 1.0f})
                for (float cosL : {0.1f, 0.6f, 0.95f}) {
                    const vec3 base(0.8f, 0.5f, 0.2f);
                    const vec3 v = polarDirection(cosV, 0.0f), l = polarDirection(cosL, 2.0f);
                    const vec3 layered = total(layeredReflectance(coreSurface(base, metallic, roughness), l, v, 0.0f));
                    const vec3 core = evalBrdf(kN, l, v, base, metallic, roughness) * cosL;
                    for (int c = 0; c < 3; ++c)
                        EXPECT_NEAR(layered[c], core[c], 1e-5f * std::max(1.0f, core[c]))
                            << "metallic " << metallic << " roughness " << roughness << " n·v " << cosV;
                }
}

bool sameBits(const LayerReflectance& a, const LayerReflectance& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(MaterialLayers, ClearcoatSheenAndAnisotropyZeroLeaveTheCoreExactly) {
    const vec3 v = polarDirection(0.6f, 0.0f), l = polarDirection(0.8f, 2.5f);
    const LayeredSurface core = coreSurface(vec3(0.7f, 0.3f, 0.9f), 0.3f, 0.4f);
    const LayerReflectance expected = layeredReflectance(core, l, v, 0.0f);
    LayeredSurface coated = core;
    coated.clearcoat = 0.0f;
    coated.clearcoatRoughness = 0.7f;
    coated.clearcoatNormal = normalize(vec3(0.3f, 0.0f, 1.0f));
    coated.clearcoatAlbedoV = 0.2f;  // whatever the table says: factor 0 passes everything
    EXPECT_TRUE(sameBits(layeredReflectance(coated, l, v, 0.0f), expected));
    LayeredSurface sheened = core;
    sheened.sheenColor = vec3(0.0f);
    sheened.sheenRoughness = 0.5f;
    sheened.sheenAlbedoV = 0.3f;
    EXPECT_TRUE(sameBits(layeredReflectance(sheened, l, v, 0.4f), expected));
    LayeredSurface isotropic = core;
    isotropic.anisotropy = 0.0f;
    isotropic.anisotropicT = vec3(1.0f, 0.0f, 0.0f);
    isotropic.anisotropicB = vec3(0.0f, 1.0f, 0.0f);
    EXPECT_TRUE(sameBits(layeredReflectance(isotropic, l, v, 0.0f), expected));
    // KHR_materials_iridescence factor 0, whatever the film's Fresnel.
    LayeredSurface filmless = core;
    filmless.iridescence = 0.0f;
    filmless.iridescenceFresnel = vec3(0.9f, 0.1f, 0.5f);
    EXPECT_TRUE(sameBits(layeredReflectance(filmless, l, v, 0.0f), expected));
}

TEST(MaterialLayers, SpecularWeightZeroIsLambert) {
    // KHR_materials_specular at 0 removes the dielectric's reflection: what is left is exactly
    // Lambert's baseColor/π, whatever the view.
    LayeredSurface s = coreSurface(vec3(0.6f, 0.4f, 0.2f), 0.0f, 0.5f);
    s.specularWeight = 0.0f;
    s.f0 = layeredF0(s.baseColor, 0.0f, dielectricF0(1.5f, vec3(1.0f)), 0.0f);
    s.f90 = layeredF90(0.0f, 0.0f);
    for (float cosV : {0.1f, 0.5f, 1.0f}) {
        const vec3 l = polarDirection(0.7f, 1.0f);
        const LayerReflectance r = layeredReflectance(s, l, polarDirection(cosV, 0.0f), 0.0f);
        EXPECT_FLOAT_EQ(r.specular.x, 0.0f);
        EXPECT_NEAR(r.diffuse.x, 0.6f / kPi * 0.7f, 1e-7f);
        EXPECT_NEAR(r.diffuse.z, 0.2f / kPi * 0.7f, 1e-7f);
    }
}

TEST(MaterialLayers, AnisotropicGgxIsGgxWhenIsotropicAndIntegratesToOne) {
    for (float alpha : {0.05f, 0.3f, 0.8f})
        for (float cosH : {0.3f, 0.8f, 0.99f}) {
            const vec3 h = polarDirection(cosH, 0.7f);
            EXPECT_NEAR(D_GGXAnisotropic(h.z, h.x, h.y, alpha, alpha), D_GGX(h.z, alpha), 2e-5f * D_GGX(h.z, alpha));
        }
    // ∫ D(h)(n·h) dω_h = 1 with t = +X, b = +Y: the stretched lobe is still normalised.
    for (const auto& [at, ab] : {std::pair{0.3f, 0.1f}, std::pair{0.8f, 0.2f}, std::pair{1.0f, 0.5f}}) {
        const double integral = integrateHemisphere(
            [&](vec3 h) { return double(D_GGXAnisotropic(h.z, h.x, h.y, at, ab)) * h.z; }, 1024, 512);
        EXPECT_NEAR(integral, 1.0, 3e-3) << "at " << at << " ab " << ab;
    }
    EXPECT_FLOAT_EQ(anisotropicAlphaT(0.2f, 0.0f), 0.2f);
    EXPECT_FLOAT_EQ(anisotropicAlphaT(0.2f, 1.0f), 1.0f);
}

TEST(MaterialLayers, CharlieDistributionIntegratesToOne) {
    // ∫ D(h)(n·h) dω_h = 1: D_Charlie is a normalised microfacet distribution at every α.
    for (float roughness : {0.1f, 0.3f, 0.6f, 1.0f}) {
        const float alpha = sheenAlpha(roughness);
        const double integral = integrateHemisphere([&](vec3 h) { return double(D_Charlie(h.z, alpha)) * h.z; });
        EXPECT_NEAR(integral, 1.0, 2e-3) << "sheen roughness " << roughness;
    }
}

// The white furnace of a fully layered material: white base (metal and dielectric), a white sheen
// and a full coat; radiance 1 from every direction. What leaves toward v is the integral of
// layeredReflectance over l, with each layer's albedo from this file's integration. A layer that
// did not hand on only 1 − E to the ones below (or the extension's min over l and v for the sheen)
// would exceed 1: a smooth white metal alone already reflects ~0.98. (The lower bound only guards
// against a layer that swallows light: with the punctual k = (r + 1)²/8 a white metal of roughness
// 0.3 seen at n·v = 0.25 reflects 0.40 on its own.)
TEST(MaterialLayers, WhiteFurnaceNeverReflectsMoreThanItReceives) {
    double worst = 0.0;
    // E_sheen from the test oracle (tests/reference/reference_brdf.h, written from the docs).
    const reference::NoVTable sheenAlbedoL([](double NoV) { return reference::sheenAlbedo(NoV, 0.5); });
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.3f, 0.6f})
            for (float cosV : {0.25f, 0.6f, 0.95f})
                for (float coat : {0.0f, 1.0f})
                    for (float sheen : {0.0f, 1.0f}) {
                        LayeredSurface s = coreSurface(vec3(1.0f), metallic, roughness);
                        const vec3 v = polarDirection(cosV, 0.0f);
                        s.clearcoat = coat;
                        s.clearcoatRoughness = 0.3f;
                        s.clearcoatAlbedoV = float(coatAlbedo(cosV, 0.3f));
                        s.sheenColor = vec3(sheen);
                        s.sheenRoughness = 0.5f;
                        s.sheenAlbedoV = float(reference::sheenAlbedo(cosV, 0.5));
                        const double out = integrateHemisphere([&](vec3 l) {
                            return double(total(layeredReflectance(s, l, v, float(sheenAlbedoL(l.z)))).x);
                        }, 256, 128);
                        worst = std::max(worst, out);
                        EXPECT_LE(out, 1.0 + 2e-3) << "metallic " << metallic << " roughness " << roughness
                                                   << " n·v " << cosV << " coat " << coat << " sheen " << sheen;
                        EXPECT_GE(out, 0.3) << "metallic " << metallic << " roughness " << roughness
                                            << " n·v " << cosV << " coat " << coat << " sheen " << sheen;
                    }
    // An anisotropic white metal (the stretched lobe under the isotropic masking term).
    for (float cosV : {0.3f, 0.7f, 1.0f}) {
        LayeredSurface s = coreSurface(vec3(1.0f), 1.0f, 0.3f);
        s.anisotropy = 0.9f;
        s.anisotropicT = vec3(1.0f, 0.0f, 0.0f);
        s.anisotropicB = vec3(0.0f, 1.0f, 0.0f);
        const vec3 v = polarDirection(cosV, 0.4f);
        const double out = integrateHemisphere([&](vec3 l) { return double(total(layeredReflectance(s, l, v, 0.0f)).x); }, 512, 256);
        worst = std::max(worst, out);
        EXPECT_LE(out, 1.0 + 2e-3) << "anisotropic, n·v " << cosV;
        EXPECT_GE(out, 0.3) << "anisotropic, n·v " << cosV;
    }
    std::printf("brightest white furnace %.4f\n", worst);
}

}  // namespace
}  // namespace pbr::shader
