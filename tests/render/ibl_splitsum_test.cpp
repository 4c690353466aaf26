// Split-sum (prefiltered cube + BRDF LUT) against GGX importance sampling with 1024 samples on a
// 3 × 3 roughness × metallic grid of white spheres in the built-in studio, 96², MSAA 1.
//
// What may differ, and why (the tolerances below come from measuring these, with margin):
// - split-sum factors ∫L·f·(n·l) into (∫L·D(n·l)) · (∫f·(n·l)), prefiltering with n = v = r, so
//   it loses the lobe's stretching and its shift away from r at oblique views (Karis 2013); the
//   error grows with roughness and with 1 − n·v, and is largest on bright, small features (the
//   studio's softboxes);
// - its prefiltered cube has 6 roughness levels interpolated trilinearly (roughness 0.5 falls
//   between levels 0.4 and 0.6), 64 samples per texel at level 1 and 4× more per coarser level;
//   the LUT is 128² with 1024 samples per texel;
// - importance sampling at 1024 Fibonacci samples with filtered (mip-matched) lookups is not
//   exact either (≲ 1% for smooth lobes, more on sharp softbox edges at low roughness).
// This is a regression guard on the size of split-sum's approximation, not an oracle: the
// oracles for split-sum are in ibl_prefilter_test.cpp (prefiltered levels and the lookup against
// closed forms) and ibl_furnace_test.cpp (its energy). What the budget below covers is the gap
// between split-sum's definition and the full integral, which has no closed form under the studio.
// Measured (this machine, lavapipe), mean relative difference per sphere, n·v > 0.3, once the
// prefilter converged to its definition (4× samples per coarser level):
//   specular: roughness 0: ≤ 0.05%; 0.5: 8.0–10.1%; 1: 19.8–23.6% (p95 of all pixels 40%);
//   final:    roughness 0: ≤ 0.05%; 0.5: 0.2–8.5%;  1: 0.4–19.8% (p95 25%; dielectrics are
//             dominated by the identical SH diffuse).
// The tolerances are those with ~30% margin: roughness 0 agrees to < 1% (both read the mirror
// direction; split-sum's mirror level is an exact copy of the radiance cube), and the growth with
// roughness is split-sum's lobe approximation under the studio's bright, compact softboxes, not
// noise (1024 samples; identical runs are bit-identical). (With the earlier 64 samples at every
// level, the noisy rough levels happened to land nearer importance sampling: 13–20%.)
// Grazing pixels (n·v ≤ 0.3, from the exact ray/sphere hit) are excluded: there the n = v
// assumption and the LUT's steep n·v edge dominate. Compared: per-pixel relative difference of
// the RGB sum, |Σ split − Σ importance| / max(Σ importance, 0.05), for the specular term alone
// (DebugView::Specular: with no lights it is exactly the IBL specular; the diffuse term is the same
// SH in both modes and would only dilute the comparison) and for the final image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

constexpr float kRoughness[3] = {0.0f, 0.5f, 1.0f};  // columns, left to right
constexpr float kMetallic[3] = {0.0f, 0.5f, 1.0f};   // rows, bottom to top
constexpr float kSpacing = 2.5f;

glm::vec3 sphereCentre(int row, int col) { return {(col - 1) * kSpacing, (row - 1) * kSpacing, 0.0f}; }

pbr::Scene gridScene(pbr::IblMode mode, pbr::DebugView view) {
    pbr::Scene scene;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            pbr::ModelDesc sphere;
            sphere.builtin = "sphere";
            sphere.transform.translation = sphereCentre(row, col);
            pbr::MaterialOverride m;
            m.index = 0;
            m.baseColorFactor = glm::vec4(1.0f);
            m.metallicFactor = kMetallic[row];
            m.roughnessFactor = kRoughness[col];
            sphere.materials.push_back(m);
            scene.models.push_back(sphere);
        }
    scene.environment.kind = pbr::EnvironmentKind::Studio;
    scene.camera.mode = pbr::CameraMode::LookAt;
    scene.camera.position = {0.0f, 0.0f, 12.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fovDeg = 35.0f;
    scene.render.width = 96;
    scene.render.height = 96;
    scene.render.msaa = 1;
    scene.render.ibl = mode;
    scene.render.iblSamples = 1024;
    scene.render.prefilterSamples = 64;
    scene.render.ambient = 0.0f;
    scene.render.view = view;
    scene.render.background = pbr::BackgroundKind::Transparent;
    return scene;
}

struct Stats {
    double mean = 0.0, p95 = 0.0, max = 0.0;
    size_t count = 0;
};

Stats statsOf(std::vector<double> v) {
    Stats s;
    s.count = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    for (double x : v) s.mean += x;
    s.mean /= double(v.size());
    s.p95 = v[std::min(v.size() - 1, size_t(0.95 * double(v.size())))];
    s.max = v.back();
    return s;
}

struct Tolerance {
    double mean, p95;
    double cellMean[3];  // per roughness column: the split-sum error grows with roughness
};

void compareModes(pbr::DebugView view, const char* label, Tolerance tol) {
    const pbr::Scene split = gridScene(pbr::IblMode::SplitSum, view);
    const pbr::Image a = render(split);
    const pbr::Image b = render(gridScene(pbr::IblMode::Importance, view));
    const pbr::CameraMatrices cam = cameraOf(split, a.width, a.height);

    std::vector<double> all, cells[3][3];
    double signedSum = 0.0;  // Σ (split − importance) / importance: which way split-sum errs
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const float* pa = a.at(x, y);
            const float* pb = b.at(x, y);
            EXPECT_EQ(pa[3] > 0.0f, pb[3] > 0.0f) << "coverage differs at " << x << "," << y;
            if (pa[3] == 0.0f) continue;
            // The sphere this pixel sees, and n·v there.
            float bestT = INFINITY, NoV = 0.0f;
            int cell = -1;
            const Ray ray = pixelRay(cam, x, y, a.width, a.height);
            for (int i = 0; i < 9; ++i) {
                const glm::vec3 c = sphereCentre(i / 3, i % 3);
                if (const auto hit = sphereHit(cam, x, y, a.width, a.height, c)) {
                    const float t = glm::dot(*hit - ray.origin, ray.dir);
                    if (t < bestT) {
                        bestT = t;
                        cell = i;
                        NoV = glm::dot(glm::normalize(*hit - c), -ray.dir);
                    }
                }
            }
            if (cell < 0 || NoV <= 0.3f) continue;
            const double sa = double(pa[0]) + pa[1] + pa[2], sb = double(pb[0]) + pb[1] + pb[2];
            const double rel = std::fabs(sa - sb) / std::max(sb, 0.05);
            all.push_back(rel);
            signedSum += (sa - sb) / std::max(sb, 0.05);
            cells[cell / 3][cell % 3].push_back(rel);
        }
    const Stats s = statsOf(all);
    std::printf("[split-sum vs importance 1024, %s] %zu px (n.v > 0.3): mean %.2f%% (signed %+.2f%%)  p95 %.2f%%  "
                "max %.2f%%\n",
                label, s.count, 100 * s.mean, 100 * signedSum / double(std::max<size_t>(1, s.count)), 100 * s.p95,
                100 * s.max);
    for (int row = 2; row >= 0; --row) {
        std::printf("  metallic %.1f:", kMetallic[row]);
        for (int col = 0; col < 3; ++col) {
            const Stats c = statsOf(cells[row][col]);
            std::printf("  r %.1f mean %5.2f%% p95 %5.2f%% (%zu)", kRoughness[col], 100 * c.mean, 100 * c.p95, c.count);
            EXPECT_GT(c.count, 150u) << "sphere metallic " << kMetallic[row] << " roughness " << kRoughness[col];
            EXPECT_LT(c.mean, tol.cellMean[col]) << label << ": sphere metallic " << kMetallic[row] << " roughness "
                                            << kRoughness[col] << " mean relative difference";
        }
        std::printf("\n");
    }
    EXPECT_LT(s.mean, tol.mean) << label << ": mean relative difference";
    EXPECT_LT(s.p95, tol.p95) << label << ": 95th percentile of the relative difference";
}

TEST(IblSplitSumVsImportance, SpecularAgreesAwayFromGrazing) {
    compareModes(pbr::DebugView::Specular, "specular", {.mean = 0.14, .p95 = 0.52, .cellMean = {0.01, 0.14, 0.31}});
}

TEST(IblSplitSumVsImportance, FinalAgreesAwayFromGrazing) {
    compareModes(pbr::DebugView::Final, "final", {.mean = 0.07, .p95 = 0.33, .cellMean = {0.01, 0.12, 0.26}});
}

}  // namespace
