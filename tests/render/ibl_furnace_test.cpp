// White furnace: the builtin unit sphere, white (base colour 1), metallic 0 or 1, roughness 0 …
// 1, inside EnvironmentKind::Uniform radiance 1, no lights, ambient 0, MSAA 1, 64², in both IBL
// modes. Every covered pixel must lie in [albedo(n·v) − tol, 1 + ε].
//
// Derivation of the bounds (see also docs/environments.md, "Furnace test"). With L(ω) ≡ 1 the
// outgoing radiance of a surface is its single-scattering directional albedo
//   ρ(n·v) = ∫_Ω f(l, v) (n·l) dω_l.
// pbrender's IBL evaluates, per pixel (shaders/pbr.frag, shaders/shared/ibl.glsl):
//   diffuse  = (1 − F(n·v))·(1 − metallic)·baseColor · E(n)/π,  E(n)/π = SH band 0 · Y00 = 1
//   specular = ∫ F(v·h)·D·G/(4 (n·l)(n·v)) (n·l) dω = F0·A(n·v, r) + B(n·v, r)
// with F = Karis's F0 + (1 − F0)·w(v·h), D = GGX(α = r²), G = Smith-Schlick with k = α/2, and
//   A = ∫ (1 − w(v·h)) G (v·h)/((n·h)(n·v)) p(h) dh,  B = ∫ w(v·h) G (v·h)/((n·h)(n·v)) p(h) dh
// over half vectors h with density p(h) = D(h)(n·h) (the f·(n·l)/pdf form: D cancels). So
//   dielectric (F0 = 0.04): ρ = (1 − F(n·v)) + 0.04·A + B
//   metal      (F0 = 1):    ρ = A + B
// The test integrates A and B with its own code — tests/reference/reference_brdf.h, written from
// docs/shading.md, not the shader's brdf.h — by a 256 × 256 midpoint rule over the GGX half-vector
// measure (θ_h from the GGX CDF, a change of variables, not the renderer's 16–1024-point
// Fibonacci set) at 257 values of n·v in [0, 1]. Single scattering loses energy (G < 1: light
// masked once is not re-scattered), so ρ < 1, most for rough metals at grazing angles; ρ itself is
// what the renderer should produce, not 1.
//
// n·v of a pixel: from the exact ray/sphere hit of the pixel centre. The mesh is a 128 × 64 UV
// sphere (inscribed, so every covered pixel centre also hits the exact sphere), whose interpolated
// normals and positions differ from the exact ones by ~1e-3, more near the silhouette; the bounds
// are therefore the minimum and maximum of ρ over n·v ± 0.05 (clamped to [0, 1]).
//
// The scene leaves render.ambient at its default: with image-based diffuse light the default
// ambient must add nothing, or the furnace would create energy.
//
// Tolerances (each covers the error sources named, with the measured worst case in toleranceBelow
// and toleranceAbove):
// - below ρ: split-sum 0.01 at n·v ≥ 0.15, 0.03 below (its LUT: 1024 Fibonacci samples per
//   texel, 128 texels in n·v and in roughness, bilinear); importance sampling with 256 samples
//   0.03 at n·v ≥ 0.15, 0.05 below.
// - above ρ: 0.01 (split-sum) and 0.02 (importance) — the same LUT and per-pixel sampling errors
//   in the other direction — and never above 1 + 2e-3 (radiance 1 everywhere: a white furnace
//   cannot brighten). A term too bright by 3% of the albedo or more fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include <filesystem>
#include <unistd.h>
#include <utility>

#include "image/image_io.h"
#include "reference/reference_brdf.h"
#include "render_test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace pbr::test;

constexpr int kTable = 257;  // n·v = i / 256
constexpr float kNoVWindow = 0.05f;
constexpr float kEpsilonAbove = 2e-3f;

struct AlbedoTable {
    std::array<double, kTable> a{}, b{};
};

// A(n·v), B(n·v) for one roughness from the test oracle (tests/reference/reference_brdf.h).
AlbedoTable integrateAlbedo(float roughness) {
    AlbedoTable t;
    for (int n = 0; n < kTable; ++n) {
        const pbr::reference::SpecularAlbedo ab = pbr::reference::specularAlbedo(double(n) / (kTable - 1), roughness);
        t.a[n] = ab.a;
        t.b[n] = ab.b;
    }
    return t;
}

const AlbedoTable& albedoTable(float roughness) {
    static std::mutex mutex;
    static std::map<float, AlbedoTable> tables;
    std::lock_guard lock(mutex);
    auto it = tables.find(roughness);
    if (it == tables.end()) it = tables.emplace(roughness, integrateAlbedo(roughness)).first;
    return it->second;
}

// ρ(n·v) of a white material with this metallic (0 or 1) at table entry k.
double albedoAt(const AlbedoTable& t, float metallic, int k) {
    const double NoV = std::max(double(k) / double(kTable - 1), 1e-4);
    const double f0 = metallic > 0.5f ? 1.0 : 0.04;
    const double specular = f0 * t.a[k] + t.b[k];
    const double diffuse = metallic > 0.5f ? 0.0 : (1.0 - f0) * (1.0 - pbr::reference::fresnelWeight(NoV));
    return diffuse + specular;
}

double albedo(const AlbedoTable& t, float metallic, float NoV) {
    const float x = std::clamp(NoV, 0.0f, 1.0f) * float(kTable - 1);
    const int k = std::min(int(x), kTable - 2);
    const double f = x - k;
    return (1.0 - f) * albedoAt(t, metallic, k) + f * albedoAt(t, metallic, k + 1);
}

// min and max of ρ over [NoV − window, NoV + window].
std::pair<double, double> albedoRangeNear(const AlbedoTable& t, float metallic, float NoV) {
    const float lo = std::max(0.0f, NoV - kNoVWindow), hi = std::min(1.0f, NoV + kNoVWindow);
    double mn = std::min(albedo(t, metallic, lo), albedo(t, metallic, hi)), mx = std::max(albedo(t, metallic, lo), albedo(t, metallic, hi));
    for (int k = int(std::ceil(lo * (kTable - 1))); k <= int(std::floor(hi * (kTable - 1))); ++k) {
        mn = std::min(mn, albedoAt(t, metallic, k));
        mx = std::max(mx, albedoAt(t, metallic, k));
    }
    return {mn, mx};
}

struct FurnaceCase {
    pbr::IblMode mode;
    float roughness;
    float metallic;
    bool panorama = false;  // a constant-1 panorama EXR instead of EnvironmentKind::Uniform
};

std::string caseName(const FurnaceCase& c) {
    std::string name = c.mode == pbr::IblMode::SplitSum ? "SplitSum" : "Importance";
    name += c.panorama ? "_Panorama" : "_Uniform";
    name += c.metallic > 0.5f ? "_Metal" : "_Dielectric";
    name += "_R" + std::to_string(int(std::lround(c.roughness * 100)));
    return name;
}

void PrintTo(const FurnaceCase& c, std::ostream* os) { *os << caseName(c); }

// A 256 × 128 panorama EXR of radiance exactly 1 (face size 64), written once per process.
const fs::path& constantPanorama() {
    static std::once_flag once;
    static fs::path path;
    std::call_once(once, [] {
        const fs::path dir = fs::path(::testing::TempDir()) / ("pbrender_ibl_furnace_" + std::to_string(getpid()));
        fs::create_directories(dir);
        pbr::Image image(256, 128);
        std::fill(image.pixels.begin(), image.pixels.end(), 1.0f);
        path = dir / "white.exr";
        pbr::writeExr(path, image, {}, pbr::ExrOptions{.fullFloat = true});
    });
    return path;
}

pbr::Scene furnaceScene(const FurnaceCase& c, pbr::BackgroundKind background) {
    pbr::Scene scene = darkSphereScene(64);
    if (c.panorama) {
        scene.environment.kind = pbr::EnvironmentKind::Panorama;
        scene.environment.file = constantPanorama();
    } else {
        scene.environment.kind = pbr::EnvironmentKind::Uniform;
        scene.environment.color = glm::vec3(1.0f);
    }
    scene.lights.clear();
    scene.render.ambient.reset();  // the default: automatic
    scene.render.msaa = 1;
    scene.render.ibl = c.mode;
    scene.render.iblSamples = 256;
    scene.render.prefilterSamples = 64;
    scene.render.iblDiffuse = true;
    scene.render.background = background;
    pbr::MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = c.metallic;
    m.roughnessFactor = c.roughness;
    return scene;
}

// How far below ρ (the minimum over the n·v window) a pixel may fall.
// Split-sum: the LUT (measured ≤ 0.0054 below ρ at n·v ≥ 0.15); 0.03 below n·v 0.15, where A and B
// change fastest across the LUT's first texels.
// Importance sampling, 256 Fibonacci samples: the point set is fixed in the tangent frame of
// basisAround(n), so the estimate depends on v's azimuth in that frame and varies from pixel to
// pixel by ±1–2% for mid roughness metals (measured: up to 0.019 below ρ, metal roughness 0.5,
// n·v ≈ 0.2; the CPU estimator with v at azimuth 0 gives 0.661 vs ρ = 0.665 there). Near grazing
// the integrand f(n·l)/pdf has a spike ∝ 1/(n·v + k) that 256 points under-sample: the CPU
// estimator gives 0.629 vs ρ = 0.645 at n·v 0.055 and 0.712 vs 0.746 at n·v 0.01 (metal,
// roughness 0.25). Hence 0.03 at n·v ≥ 0.15 and 0.05 below.
float toleranceBelow(pbr::IblMode mode, float NoV) {
    if (mode == pbr::IblMode::SplitSum) return NoV >= 0.15f ? 0.01f : 0.03f;
    return NoV >= 0.15f ? 0.03f : 0.05f;
}

// How far above ρ (the maximum over the n·v window) a pixel may rise: the same estimator errors.
float toleranceAbove(pbr::IblMode mode) { return mode == pbr::IblMode::SplitSum ? 0.01f : 0.02f; }

class IblFurnace : public ::testing::TestWithParam<FurnaceCase> {};

TEST_P(IblFurnace, EveryPixelWithinItsSingleScatteringAlbedo) {
    const FurnaceCase c = GetParam();
    const AlbedoTable& table = albedoTable(c.roughness);

    const pbr::Scene scene = furnaceScene(c, pbr::BackgroundKind::Transparent);
    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);

    int covered = 0, belowBound = 0, aboveBound = 0, aboveOne = 0;
    float maxValue = 0.0f, minMargin = INFINITY, worstNoV = 0.0f, worstValue = 0.0f;
    double worstBound = 0.0, maxRho = 0.0;
    double under = 0.0, over = 0.0, underGrazing = 0.0;  // max ρ(n·v) − value, value − ρ(n·v)
    glm::ivec2 worstPixel(-1);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 p = pixel(image, x, y);
            if (p.a == 0.0f) continue;
            ++covered;
            const std::optional<glm::vec3> hit = sphereHit(cam, x, y, image.width, image.height);
            float NoV = 0.0f;
            if (hit) NoV = std::max(0.0f, glm::dot(glm::normalize(*hit), glm::normalize(cam.position - *hit)));
            const auto [rhoLo, rhoHi] = albedoRangeNear(table, c.metallic, NoV);
            const double bound = rhoLo - toleranceBelow(c.mode, NoV);
            const double upper = rhoHi + toleranceAbove(c.mode);
            const double rho = albedo(table, c.metallic, NoV);
            maxRho = std::max(maxRho, rho);
            (NoV >= 0.15f ? under : underGrazing) = std::max(NoV >= 0.15f ? under : underGrazing, rho - p.r);
            over = std::max(over, p.r - rho);
            for (int ch = 0; ch < 3; ++ch) {
                const float value = p[ch];
                maxValue = std::max(maxValue, value);
                if (!(value <= 1.0f + kEpsilonAbove)) {
                    if (++aboveOne <= 5)
                        ADD_FAILURE() << "pixel " << x << "," << y << " ch " << ch << " = " << value
                                      << " > 1 + " << kEpsilonAbove << " (n·v " << NoV << ")";
                }
                const float margin = value - float(bound);
                if (margin < minMargin) {
                    minMargin = margin;
                    worstPixel = {x, y};
                    worstNoV = NoV;
                    worstValue = value;
                    worstBound = bound;
                }
                if (!(value <= upper) && ++aboveBound <= 5)
                    ADD_FAILURE() << "pixel " << x << "," << y << " ch " << ch << " = " << value << " > bound "
                                  << upper << " (ρ(n·v = " << NoV << ") = " << albedo(table, c.metallic, NoV)
                                  << ", tol " << toleranceAbove(c.mode) << ")";
                if (!(value >= bound)) {
                    if (++belowBound <= 5)
                        ADD_FAILURE() << "pixel " << x << "," << y << " ch " << ch << " = " << value
                                      << " < bound " << bound << " (ρ(n·v = " << NoV
                                      << ") = " << albedo(table, c.metallic, NoV) << ", tol "
                                      << toleranceBelow(c.mode, NoV) << ")";
                }
            }
        }
    std::printf("[furnace] %-34s max %.5f (rho max %.5f); rho-value max %.4f (n.v>=.15) %.4f (grazing), "
                "value-rho max %.4f; tightest (%d,%d) n.v %.3f: %.5f vs bound %.5f\n",
                caseName(c).c_str(), maxValue, maxRho, under, underGrazing, over, worstPixel.x, worstPixel.y,
                worstNoV, worstValue, worstBound);
    EXPECT_EQ(aboveOne, 0);
    EXPECT_EQ(aboveBound, 0);
    EXPECT_EQ(belowBound, 0);
    EXPECT_LE(maxRho, 1.0 + 1e-5) << "the CPU albedo itself exceeds 1";
    EXPECT_GT(covered, 1000);

    // The same frame with the environment as background: the sphere's pixels are unchanged and
    // every background pixel shows the furnace radiance 1.
    const pbr::Image withSky = render(furnaceScene(c, pbr::BackgroundKind::Environment));
    int skyOff = 0, sphereChanged = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 p = pixel(image, x, y), q = pixel(withSky, x, y);
            if (p.a == 0.0f) {
                skyOff += std::fabs(q.r - 1.0f) > 1e-5f || std::fabs(q.g - 1.0f) > 1e-5f || std::fabs(q.b - 1.0f) > 1e-5f;
            } else {
                sphereChanged += glm::vec3(p) != glm::vec3(q);
            }
        }
    EXPECT_EQ(skyOff, 0) << "background pixels that are not the furnace radiance 1";
    EXPECT_EQ(sphereChanged, 0) << "sphere pixels that change with the background";
}

std::vector<FurnaceCase> furnaceCases() {
    std::vector<FurnaceCase> cases;
    // Uniform in both modes; split-sum also from a constant panorama (its cube is 64², big enough
    // for the 6-level prefiltered cube).
    for (auto [mode, panorama] : {std::pair{pbr::IblMode::SplitSum, false}, std::pair{pbr::IblMode::SplitSum, true},
                                  std::pair{pbr::IblMode::Importance, false}})
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
                cases.push_back({mode, roughness, metallic, panorama});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(IblMaterials, IblFurnace, ::testing::ValuesIn(furnaceCases()),
                         [](const auto& p) { return caseName(p.param); });

}  // namespace
