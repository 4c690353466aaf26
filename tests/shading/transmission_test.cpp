// KHR_materials_transmission and KHR_materials_volume (shaders/shared/transmission.h) against
// closed forms: Beer–Lambert's law, Snell's law for the path through a volume, and the mirrored
// lobe of punctual transmission, which must pass exactly what the same GGX lobe reflects.
#include <gtest/gtest.h>

#include <cmath>

#include "shading/shading_test_util.h"
#include "shared/transmission.h"

namespace pbr::shader {
namespace {

using test::polarDirection;

const vec3 kNormal(0.0f, 0.0f, 1.0f);

TEST(Transmission, RoughnessOfTheRefractedLobeGrowsWithTheIorUpTo1Point5) {
    EXPECT_EQ(transmissionRoughness(0.8f, 1.0f), 0.0f);  // IOR 1 bends nothing: no blur
    EXPECT_FLOAT_EQ(transmissionRoughness(0.8f, 1.25f), 0.4f);
    EXPECT_FLOAT_EQ(transmissionRoughness(0.8f, 1.5f), 0.8f);
    EXPECT_FLOAT_EQ(transmissionRoughness(0.8f, 2.42f), 0.8f);
}

TEST(Transmission, VolumeTransmittanceFollowsBeerLambert) {
    const vec3 color(0.1f, 0.5f, 0.9f);
    const float distance = 0.5f, inverse = 1.0f / distance;
    // After the attenuation distance exactly the attenuation colour is left; after twice, its square.
    const vec3 once = volumeTransmittance(color, inverse, distance);
    const vec3 twice = volumeTransmittance(color, inverse, 2.0f * distance);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(once[c], color[c], 1e-6f);
        EXPECT_NEAR(twice[c], color[c] * color[c], 1e-6f);
        // exp(−σ d) with σ = −ln(colour) / distance, Beer–Lambert's own form.
        const float sigma = -std::log(color[c]) / distance;
        EXPECT_NEAR(volumeTransmittance(color, inverse, 0.3f)[c], std::exp(-sigma * 0.3f), 1e-6f);
        // Two slabs in a row absorb like one of their total thickness.
        EXPECT_NEAR(volumeTransmittance(color, inverse, 0.2f)[c] * volumeTransmittance(color, inverse, 0.7f)[c],
                    volumeTransmittance(color, inverse, 0.9f)[c], 1e-6f);
    }
    EXPECT_EQ(volumeTransmittance(color, 0.0f, 10.0f), vec3(1.0f));  // infinite distance: clear
    EXPECT_EQ(volumeTransmittance(color, inverse, 0.0f), vec3(1.0f));
    EXPECT_EQ(volumeTransmittance(vec3(0.0f), inverse, 0.1f), vec3(0.0f));  // opaque medium
}

TEST(Transmission, PathThroughAVolumeObeysSnellsLaw) {
    EXPECT_EQ(volumeTransmissionRay(kNormal, kNormal, 0.0f, 1.5f), vec3(0.0f));  // thin-walled
    const vec3 headOn = volumeTransmissionRay(kNormal, kNormal, 0.3f, 1.5f);
    EXPECT_NEAR(headOn.z, -0.3f, 1e-6f);
    for (float ior : {1.0f, 1.33f, 1.5f, 2.42f})
        for (float cosIncidence : {0.9f, 0.5f, 0.1f}) {
            const vec3 v = polarDirection(cosIncidence, 0.7f);
            const vec3 ray = volumeTransmissionRay(kNormal, v, 0.25f, ior);
            EXPECT_NEAR(glm::length(ray), 0.25f, 1e-5f);
            const float sinIncidence = std::sqrt(1.0f - cosIncidence * cosIncidence);
            const float sinRefracted = std::sqrt(ray.x * ray.x + ray.y * ray.y) / 0.25f;
            EXPECT_NEAR(sinRefracted, sinIncidence / ior, 1e-5f) << "ior " << ior << ", cos " << cosIncidence;
            EXPECT_LT(ray.z, 0.0f);  // into the surface
            // In the plane of incidence, on the far side of the normal from v.
            EXPECT_LT(ray.x * v.x + ray.y * v.y, 0.0f);
        }
}

// ∫ over the lower hemisphere of punctualTransmission dω_l, midpoint rule in (cos θ, φ).
vec3 transmittedAlbedo(vec3 v, float roughness, float ior, vec3 f0, vec3 f90) {
    constexpr int kTheta = 512, kPhi = 256;
    vec3 sum(0.0f);
    for (int i = 0; i < kTheta; ++i)
        for (int j = 0; j < kPhi; ++j) {
            const float cosTheta = -(float(i) + 0.5f) / kTheta;
            const vec3 l = polarDirection(cosTheta, 2.0f * kPi * (float(j) + 0.5f) / kPhi);
            sum += punctualTransmission(kNormal, v, l, roughness, ior, f0, f90, vec3(1.0f));
        }
    return sum * (2.0f * kPi / (kTheta * kPhi));
}

// The same lobe reflected: ∫ over the upper hemisphere of D G / (4 n·l n·v) n·l dω_l with F = 1.
float reflectedAlbedo(vec3 v, float roughness) {
    constexpr int kTheta = 512, kPhi = 256;
    float sum = 0.0f;
    for (int i = 0; i < kTheta; ++i)
        for (int j = 0; j < kPhi; ++j) {
            const float cosTheta = (float(i) + 0.5f) / kTheta;
            const vec3 l = polarDirection(cosTheta, 2.0f * kPi * (float(j) + 0.5f) / kPhi);
            const vec3 h = normalize(l + v);
            const float NoV = dot(kNormal, v);
            sum += D_GGX(dot(kNormal, h), roughness * roughness) * G_Smith(cosTheta, NoV, kPunctual(roughness)) /
                   (4.0f * cosTheta * NoV) * cosTheta;
        }
    return sum * (2.0f * kPi / (kTheta * kPhi));
}

TEST(Transmission, PunctualTransmissionPassesWhatTheMirroredLobeWouldReflect) {
    for (float roughness : {0.4f, 0.7f, 1.0f})
        for (float cosView : {0.95f, 0.6f}) {
            const vec3 v = polarDirection(cosView, 0.3f);
            // No Fresnel loss: the transmitted lobe carries exactly the reflected lobe's albedo.
            const float expected = reflectedAlbedo(v, roughness);
            const vec3 lossless = transmittedAlbedo(v, roughness, 1.5f, vec3(0.0f), vec3(0.0f));
            EXPECT_NEAR(lossless.x, expected, 2e-3f) << "roughness " << roughness << ", n·v " << cosView;
            // With the dielectric's Fresnel it passes less, and never more than arrives.
            const vec3 glass = transmittedAlbedo(v, roughness, 1.5f, vec3(0.04f), vec3(1.0f));
            EXPECT_LT(glass.x, lossless.x);
            EXPECT_LE(glass.x, 1.0f);
        }
}

TEST(Transmission, NoPunctualTransmissionFromLightsInFront) {
    const vec3 v = polarDirection(0.8f, 0.0f);
    EXPECT_EQ(punctualTransmission(kNormal, v, polarDirection(0.5f, 2.0f), 0.5f, 1.5f, vec3(0.04f), vec3(1.0f), vec3(1.0f)),
              vec3(0.0f));
}

}  // namespace
}  // namespace pbr::shader
