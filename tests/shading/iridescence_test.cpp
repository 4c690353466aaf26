// KHR_materials_iridescence's thin-film Fresnel (shaders/shared/iridescence.h) against closed
// forms and an independent brute-force computation: the Airy reflectance of the film summed over
// the visible spectrum with the CIE 1931 colour-matching functions (Wyman, Sloan & Shirley 2013's
// piecewise-Gaussian fit, not the Fourier-space fit of Belcour & Barla that the shader uses).
#include "shared/iridescence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace pbr::shader {
namespace {

// CIE 1931 x̄, ȳ, z̄ at a wavelength in nm (Wyman et al. 2013, multi-lobe fit).
double asymmetricGaussian(double x, double mu, double below, double above) {
    const double t = (x - mu) / (x < mu ? below : above);
    return std::exp(-0.5 * t * t);
}
glm::dvec3 cieColourMatching(double nm) {
    return {1.056 * asymmetricGaussian(nm, 599.8, 37.9, 31.0) +
                0.362 * asymmetricGaussian(nm, 442.0, 16.0, 26.7) -
                0.065 * asymmetricGaussian(nm, 501.1, 20.4, 26.2),
            0.821 * asymmetricGaussian(nm, 568.8, 46.9, 40.5) +
                0.286 * asymmetricGaussian(nm, 530.9, 16.3, 31.1),
            1.217 * asymmetricGaussian(nm, 437.0, 11.8, 36.0) +
                0.681 * asymmetricGaussian(nm, 459.0, 26.0, 13.8)};
}

// XYZ → linear Rec.709 (sRGB primaries, D65), the standard matrix.
glm::dvec3 xyzToRec709(glm::dvec3 c) {
    return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
            -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
            0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

// The Airy reflectance of a film between two interfaces of intensity reflectance R12 and R23
// (real amplitudes, signed by their phase of 0 or π; r21 = −r12, t12·t21 = 1 − R12), with a round
// trip of phase δ: |r12 + r23 e^{iδ}|² / |1 + r12 r23 e^{iδ}|², the sum of all reflected waves.
double airyReflectance(double R12, double R23, double phi12, double phi23, double delta) {
    const double r12 = std::sqrt(R12) * std::cos(phi12), r23 = std::sqrt(R23) * std::cos(phi23);
    const std::complex<double> e = std::polar(1.0, delta);
    return std::norm((r12 + r23 * e) / (1.0 + r12 * r23 * e));
}

// One channel's film seen through the eye: ∫ R(λ) c̄(λ) dλ / ∫ ȳ dλ → Rec.709, 380–780 nm in 0.5 nm
// steps. `meanRemoved` subtracts the Airy function's mean over δ first (the part the shader does
// not integrate spectrally but passes on as it is).
glm::dvec3 bruteForceFilm(double R12, double R23, double phi12, double phi23, double opd,
                          double mean) {
    glm::dvec3 xyz(0.0);
    double ySum = 0.0;
    for (double nm = 380.0; nm <= 780.0; nm += 0.5) {
        const glm::dvec3 cmf = cieColourMatching(nm);
        xyz += cmf * (airyReflectance(R12, R23, phi12, phi23, 2.0 * kPi * opd / nm) - mean);
        ySum += cmf.y;
    }
    return xyzToRec709(xyz / ySum);
}

// The mean of the Airy reflectance over a period of δ (midpoint rule).
double airyMean(double R12, double R23, double phi12, double phi23) {
    const int steps = 4096;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i)
        sum += airyReflectance(R12, R23, phi12, phi23, 2.0 * kPi * (i + 0.5) / steps);
    return sum / steps;
}

TEST(Iridescence, ThicknessZeroIsTheBareBaseFresnel) {
    // The extension: a film of thickness 0 is no film. Exactly the core's Schlick Fresnel.
    for (const vec3 f0 : {vec3(0.04f), vec3(0.9f, 0.6f, 0.3f), vec3(0.0f)})
        for (float cosTheta : {0.05f, 0.5f, 1.0f}) {
            const vec3 bare = F_SchlickSG(f0, vec3(1.0f), cosTheta);
            const vec3 film = iridescentFresnel(1.3f, cosTheta, 0.0f, f0, vec3(1.0f));
            EXPECT_EQ(film.x, bare.x);
            EXPECT_EQ(film.y, bare.y);
            EXPECT_EQ(film.z, bare.z);
        }
}

TEST(Iridescence, InterfacesFollowSnellAndFresnelAtNormalIncidence) {
    // A film of IOR 1.3, 300 nm, over a dielectric of IOR 1.5 (F0 0.04), seen head-on.
    const ThinFilm head = thinFilmInterfaces(1.0f, 1.3f, 1.0f, 300.0f, vec3(0.04f));
    const float r12 = (0.3f / 2.3f) * (0.3f / 2.3f);
    EXPECT_NEAR(head.R12, r12 + (1.0f - r12) * fresnelWeight(1.0f), 1e-7f);
    const float r23 = (0.2f / 2.8f) * (0.2f / 2.8f);  // the base's IOR 1.5 recovered from its F0
    EXPECT_NEAR(head.R23.x, r23 + (1.0f - r23) * fresnelWeight(1.0f), 1e-5f);
    EXPECT_NEAR(head.opd, 2.0f * 1.3f * 300.0f, 1e-3f);
    EXPECT_NEAR(head.phase.x, kPi,
                1e-6f);  // π off the outside (r21 = −r12); none off the denser base
    EXPECT_FALSE(head.totalReflection);
    // At 60° the path in the film shortens by cos θ2 = √(1 − sin²θ1 / 1.3²).
    const ThinFilm oblique = thinFilmInterfaces(1.0f, 1.3f, 0.5f, 300.0f, vec3(0.04f));
    EXPECT_NEAR(oblique.opd, 2.0f * 1.3f * 300.0f * std::sqrt(1.0f - 0.75f / 1.69f), 1e-3f);
    // A film denser than the base (IOR 1.8 over 1.5) reflects off the base with a phase of π.
    EXPECT_NEAR(thinFilmInterfaces(1.0f, 1.8f, 1.0f, 300.0f, vec3(0.04f)).phase.x, 2.0f * kPi,
                1e-6f);
}

// Belcour & Barla's analytical integration against the brute-force spectrum: the mean (m = 0)
// term is the Airy function's mean over δ; the interference around it, integrated over the
// spectrum with independent colour-matching functions, agrees within 25% of its own amplitude
// (2·|C1| = 2·|Rs − T121|·√(R12·R23), the first harmonic's) plus 1e-3. That is what the Gaussian
// fits cost at long path differences (up to 2.9 µm here) and the cut after two harmonics costs
// where the interfaces reflect strongly (metal-like base at grazing view): measured worst 19%,
// 0.034 absolute. A wrong phase, path difference or refraction angle is off by the whole amplitude.
// Film and base differ a lot (IOR 1.8 over a dielectric, 1.3 over a metal-like F0).
TEST(Iridescence, SpectralIntegrationMatchesBruteForceAiry) {
    struct Case {
        float filmIor;
        vec3 baseF0;
    };
    double worst = 0.0;
    for (const Case c :
         {Case{1.8f, vec3(0.04f)}, Case{1.3f, vec3(0.04f)}, Case{1.3f, vec3(0.9f, 0.6f, 0.3f)}})
        for (float thickness : {150.0f, 300.0f, 500.0f, 800.0f})
            for (float cosTheta : {1.0f, 0.7f, 0.3f}) {
                const ThinFilm f =
                    thinFilmInterfaces(1.0f, c.filmIor, cosTheta, thickness, c.baseF0);
                const vec3 model = filmSpectralReflectance(f);
                for (int ch = 0; ch < 3; ++ch) {
                    // Phases and path from the optics, not from the model: φ23 = π where the base
                    // is less dense than the film (every film here is denser than air: φ12 = 0).
                    const double root = std::sqrt(double(c.baseF0[ch]));
                    const double phi23 = (1.0 + root) / (1.0 - root) < c.filmIor ? kPi : 0.0;
                    const double sin1Sq = 1.0 - double(cosTheta) * cosTheta;
                    const double opd = 2.0 * c.filmIor * thickness *
                                       std::sqrt(1.0 - sin1Sq / (double(c.filmIor) * c.filmIor));
                    const double mean = airyMean(f.R12, f.R23[ch], 0.0, phi23);
                    const double Rs = f.T121 * f.T121 * f.R23[ch] / (1.0 - f.R12 * f.R23[ch]);
                    EXPECT_NEAR(f.R12 + Rs, mean, 2e-6) << "the incoherent mean";
                    const double brute =
                        bruteForceFilm(f.R12, f.R23[ch], 0.0, phi23, opd, mean)[ch];
                    const double amplitude =
                        2.0 * std::abs(Rs - f.T121) * std::sqrt(f.R12 * f.R23[ch]);
                    const double interference = double(model[ch]) - (f.R12 + Rs);
                    const double error = std::abs(interference - brute);
                    worst = std::max(worst, error / (amplitude + 1e-9));
                    EXPECT_LE(error, 0.25 * amplitude + 1e-3)
                        << "film IOR " << c.filmIor << " base F0 " << c.baseF0[ch] << " thickness "
                        << thickness << " cos θ " << cosTheta << " channel " << ch << ": model "
                        << interference << " brute force " << brute << " amplitude " << amplitude;
                }
            }
    std::printf("largest error / interference amplitude %.4f\n", worst);
}

TEST(Iridescence, ReflectanceStaysWithinZeroAndOne) {
    // F_film is a reflectance: in [0, 1] for every film, base, thickness and angle, metals
    // included.
    for (float filmIor : {1.0f, 1.3f, 2.0f, 3.0f})
        for (const vec3 f0 : {vec3(0.0f), vec3(0.04f), vec3(1.0f, 0.8f, 0.2f), vec3(1.0f)})
            for (float thickness = 0.0f; thickness <= 1200.0f; thickness += 25.0f)
                for (float cosTheta : {0.0f, 0.01f, 0.2f, 0.5f, 0.9f, 1.0f}) {
                    const vec3 F = iridescentFresnel(filmIor, cosTheta, thickness, f0, vec3(1.0f));
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_GE(F[c], 0.0f);
                        EXPECT_LE(F[c], 1.0f)
                            << "film IOR " << filmIor << " thickness " << thickness;
                        EXPECT_TRUE(std::isfinite(F[c]));
                    }
                }
}

}  // namespace
}  // namespace pbr::shader
