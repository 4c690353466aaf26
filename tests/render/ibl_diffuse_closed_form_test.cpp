// Diffuse image-based light against a closed form, not against pbrender's own code.
//
// The environment is a panorama of radiance L(d) = 1 + b·d + Q(d), with Q a traceless quadratic
// form (every band-2 harmonic shape: xy, yz, xz, x² − y², 2z² − x² − y²). By the Funk–Hecke
// theorem the irradiance of a surface with normal n is then exactly
//   E(n) = ∫ L(ω) max(0, n·ω) dω = π + (2π/3) b·n + (π/4) Q(n),
// a fact the test also checks by brute-force quadrature before relying on it. SH9 represents such
// an L exactly, so the renderer's projection, cosine convolution, rotation and GPU evaluation of
// all nine coefficients (bands 0–2) are what is under test.
//
// A white dielectric sphere (roughness 1) is rendered in the `diffuse` debug view: pbrender's
// diffuse IBL is (1 − F(n·v))·baseColor·E(n)/π (docs/shading.md), with F Schlick's Fresnel of
// F0 = 0.04, computed here with the exact (1 − x)⁵. With the environment rotated by θ about +Y the
// world normal n sees the environment's irradiance at R_y(−θ)·n (docs/environments.md).
//
// Error budget (tolerance 2% relative + 0.004 absolute): Karis's spherical-Gaussian Fresnel differs
// from (1 − x)⁵ by ≤ 3.8e-3 (so 1 − F by ≤ 0.0037); the 256 × 128 panorama → 64² cube → SH
// projection of a smooth quadratic is exact up to discretisation (≈ 1e-3 relative); the mesh's
// interpolated normals differ from the exact sphere's by ≈ 1e-3, which moves E by < 0.2%. An
// unrotated lookup errs by up to (2π/3)|b|·2/π ≈ 0.6 of E's mean, a dropped band by ≥ 10%.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>
#include <unistd.h>

#include "image/image_io.h"
#include "render_test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace pbr::test;

constexpr double kPi = 3.14159265358979323846;
const glm::dvec3 kLinear(0.35, 0.15, -0.25);

// The band-2 part: traceless, so its clamped-cosine convolution is (π/4)·Q.
double quadratic(glm::dvec3 d) {
    return 0.12 * d.x * d.y + 0.08 * d.y * d.z + 0.16 * d.x * d.z + 0.10 * (d.x * d.x - d.y * d.y) +
           0.05 * (2.0 * d.z * d.z - d.x * d.x - d.y * d.y);
}

double radiance(glm::dvec3 d) { return 1.0 + glm::dot(kLinear, d) + quadratic(d); }

double irradiance(glm::dvec3 n) { return kPi + 2.0 * kPi / 3.0 * glm::dot(kLinear, n) + kPi / 4.0 * quadratic(n); }

glm::dvec3 panoramaDirection(double u, double v) {  // docs/environments.md: u = 0.5 + atan2(z, x)/2π, v = acos(y)/π
    const double phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

const fs::path& panoramaFile() {
    static std::once_flag once;
    static fs::path path;
    std::call_once(once, [] {
        const fs::path dir = fs::path(::testing::TempDir()) / ("pbrender_ibl_diffuse_" + std::to_string(getpid()));
        fs::create_directories(dir);
        pbr::Image pano(256, 128);
        for (int y = 0; y < pano.height; ++y)
            for (int x = 0; x < pano.width; ++x) {
                const float value = float(radiance(panoramaDirection((x + 0.5) / pano.width, (y + 0.5) / pano.height)));
                float* p = pano.at(x, y);
                p[0] = p[1] = p[2] = value;
                p[3] = 1.0f;
            }
        path = dir / "quadratic.exr";
        pbr::writeExr(path, pano, {}, pbr::ExrOptions{.fullFloat = true});
    });
    return path;
}

// The closed form is the oracle, so check it: midpoint quadrature of L·max(0, n·ω) over the
// sphere, at a few normals.
TEST(IblDiffuseClosedForm, FunkHeckeIrradianceMatchesQuadrature) {
    for (const glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, 2, -0.5)), glm::dvec3(-1, 0, 0)}) {
        constexpr int kTheta = 600, kPhi = 1200;
        double sum = 0.0, minL = INFINITY;
        for (int j = 0; j < kTheta; ++j) {
            const double theta = (j + 0.5) / kTheta * kPi;
            for (int i = 0; i < kPhi; ++i) {
                const double phi = (i + 0.5) / kPhi * 2.0 * kPi;
                const glm::dvec3 w(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
                const double l = radiance(w);
                minL = std::min(minL, l);
                sum += l * std::max(0.0, glm::dot(n, w)) * std::sin(theta);
            }
        }
        sum *= (kPi / kTheta) * (2.0 * kPi / kPhi);
        EXPECT_NEAR(sum, irradiance(n), 1e-4 * irradiance(n)) << n.x << "," << n.y << "," << n.z;
        EXPECT_GT(minL, 0.2) << "the test radiance must be positive everywhere";
    }
}

class IblDiffuseClosedForm : public ::testing::TestWithParam<float> {};

TEST_P(IblDiffuseClosedForm, LambertianSphereMatchesFunkHecke) {
    const float rotationDeg = GetParam();
    pbr::Scene scene = darkSphereScene(97);
    scene.environment.kind = pbr::EnvironmentKind::Panorama;
    scene.environment.file = panoramaFile();
    scene.environment.rotationDeg = rotationDeg;
    scene.render.ibl = pbr::IblMode::Importance;
    scene.render.iblSamples = 4;
    scene.render.iblDiffuse = true;
    scene.render.view = pbr::DebugView::Diffuse;
    pbr::MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;

    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
    const double c = std::cos(glm::radians(double(rotationDeg))), s = std::sin(glm::radians(double(rotationDeg)));
    int checked = 0, bad = 0;
    double worst = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::optional<glm::vec3> hit = sphereHit(cam, x, y, image.width, image.height);
            if (!hit) continue;
            const glm::dvec3 n = glm::normalize(glm::dvec3(*hit));
            const double NoV = glm::dot(n, glm::normalize(glm::dvec3(cam.position) - glm::dvec3(*hit)));
            if (NoV < 0.3) continue;  // near the silhouette the mesh and the exact sphere part
            // The environment frame's normal: R_y(−θ)·n.
            const glm::dvec3 e(c * n.x - s * n.z, n.y, s * n.x + c * n.z);
            const double fresnel = 0.04 + 0.96 * std::pow(1.0 - NoV, 5.0);
            const double expected = (1.0 - fresnel) * irradiance(e) / kPi;
            const double got = pixel(image, x, y).g;
            const double error = std::abs(got - expected);
            worst = std::max(worst, error / expected);
            ++checked;
            if (!(error <= 0.02 * expected + 0.004) && ++bad <= 5)
                ADD_FAILURE() << "pixel " << x << "," << y << " (n " << n.x << "," << n.y << "," << n.z << "): " << got
                              << ", closed form " << expected;
        }
    std::printf("[diffuse closed form] rotation %g: %d pixels, worst relative error %.4f\n", rotationDeg, checked,
                worst);
    EXPECT_GT(checked, 2000);
    EXPECT_EQ(bad, 0);
}

INSTANTIATE_TEST_SUITE_P(Rotations, IblDiffuseClosedForm, ::testing::Values(0.0f, 90.0f, 180.0f, 237.0f),
                         [](const auto& p) { return "Rot" + std::to_string(int(p.param)); });

}  // namespace
