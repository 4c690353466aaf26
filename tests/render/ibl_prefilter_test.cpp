// The split-sum prefiltered cube, read back from the device and checked against expectations
// that do not come from the prefilter's code.
//
// 1. Resolution and aliasing. Source: a 256² cube of sparse bright texels (16 in every fourth
//    texel of every fourth row, 0 elsewhere), whose box mips are exactly 1 from level 2 on.
//    - Level 0 (roughness 0, a mirror) must be the source itself: same size, same texels, so
//      mirror reflections keep the environment's full detail.
//    - Every other level must show the mean, 1, at every texel (GGX lobes of roughness ≥ 0.2
//      cover many dots): a level that point-samples a finer source mip instead picks or misses
//      dots and sparkles between 0 and 4. Tolerance ±0.25 (64 samples per texel; the lobe of
//      roughness 0.2 spans ~2 texels of level 1).
// 2. Values. Source: a linear environment L(d) = c + b·d. By symmetry the GGX-weighted average
//    about n is c + s(roughness)·(b·n), with s from a 1-D quadrature (reference_brdf.h). Level m
//    must hold roughness m/(levels − 1) (src/render/ibl_precompute.h). Tolerance 0.01 + 3% of
//    |b|: the Fibonacci estimator (its azimuthal sum cancels the tangential part of b only
//    approximately; measured worst 0.018 at level 1 with 64 samples, ≤ 0.01 at the coarser
//    levels, which get 4× more samples each, and → 0 as samples grow) and filtered lookups of the
//    box-filtered cube. Adjacent levels' s differ by ≥ 0.07 (0.988, 0.918, 0.815, 0.726, 0.667),
//    i.e. by up to 0.06 here, so a level holding its neighbour's roughness fails.
// 3. The lookup. A white metal sphere rendered in split-sum mode in the same linear environment
//    (as a panorama) shows, in the specular view, (c + s̃(r)·b·R)·(A + B)(n·v, r): R the mirror
//    direction, s̃ the trilinear blend of the two levels around lod = r·(levels − 1), A + B the
//    directional albedo from reference_brdf.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <unistd.h>

#include "environment/cubemap.h"
#include "gpu/context.h"
#include "reference/reference_brdf.h"
#include "image/image_io.h"
#include "render/ibl_precompute.h"
#include "render_test_util.h"

namespace {

using namespace pbr;

gpu::Context& context() {
    static gpu::Context ctx(GpuOptions{.validate = true});
    return ctx;
}

vk::raii::Sampler trilinearSampler(const gpu::Context& ctx) {
    return ctx.device().createSampler({.magFilter = vk::Filter::eLinear,
                                       .minFilter = vk::Filter::eLinear,
                                       .mipmapMode = vk::SamplerMipmapMode::eLinear,
                                       .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                       .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                       .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                       .maxLod = VK_LOD_CLAMP_NONE});
}

Cubemap prefilterOnDevice(const Cubemap& source, int samples) {
    gpu::Context& ctx = context();
    IblPrecompute precompute(ctx);
    const gpu::Image radiance = uploadCube(ctx, source);
    const vk::raii::Sampler sampler = trilinearSampler(ctx);
    const gpu::Image prefiltered = precompute.prefilter(ctx, radiance, *sampler, samples);
    return readbackCube(ctx, prefiltered);
}

TEST(IblPrefilter, MirrorLevelIsTheSourceAndRougherLevelsDoNotAlias) {
    constexpr int kSize = 256;
    Cubemap source = makeCubemap(kSize);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < kSize; y += 4)
            for (int x = 0; x < kSize; x += 4) {
                float* t = cubeTexel(source, 0, face, x, y);
                t[0] = t[1] = t[2] = 16.0f;
            }
    generateMips(source);
    ASSERT_FLOAT_EQ(cubeTexel(source, 2, 0, 5, 7)[0], 1.0f) << "the mean of the dot pattern";

    const Cubemap out = prefilterOnDevice(source, 64);
    ASSERT_EQ(out.size, kSize) << "the mirror level must keep the source's resolution";
    ASSERT_GE(out.mipCount, 2);
    int differing = 0;
    for (size_t i = 0; i < out.levels[0].size(); ++i) differing += out.levels[0][i] != source.levels[0][i];
    EXPECT_EQ(differing, 0) << "level 0 must be an exact copy of the source";

    for (int level = 1; level < out.mipCount; ++level) {
        const int s = cubeLevelSize(out, level);
        float lo = INFINITY, hi = -INFINITY;
        for (int face = 0; face < 6; ++face)
            for (int y = 0; y < s; ++y)
                for (int x = 0; x < s; ++x) {
                    const float v = cubeTexel(out, level, face, x, y)[1];
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
        std::printf("[prefilter dots] level %d (%d²): %.4f … %.4f\n", level, s, lo, hi);
        EXPECT_GE(lo, 0.75f) << "level " << level << " misses dots: aliasing";
        EXPECT_LE(hi, 1.25f) << "level " << level << " sparkles: aliasing";
    }
}

TEST(IblPrefilter, LevelsHoldTheirRoughnessOnALinearEnvironment) {
    constexpr int kSize = 64;
    const float c = 1.5f;
    const glm::vec3 b(0.6f, 0.3f, -0.5f);
    Cubemap source = makeCubemap(kSize);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const glm::vec3 d = cubeDirection(face, (x + 0.5f) / kSize, (y + 0.5f) / kSize);
                float* t = cubeTexel(source, 0, face, x, y);
                t[0] = t[1] = t[2] = c + glm::dot(b, d);
            }
    generateMips(source);

    const Cubemap out = prefilterOnDevice(source, 64);
    const float tolerance = 0.01f + 0.03f * glm::length(b);
    for (int level = 0; level < out.mipCount; ++level) {
        // docs/shading.md: mip m of L holds roughness 1 − √(1 − m/(L − 1)).
        const double roughness = out.mipCount > 1 ? 1.0 - std::sqrt(1.0 - double(level) / (out.mipCount - 1)) : 0.0;
        const double scale = reference::prefilterLinearScale(roughness);
        const int s = cubeLevelSize(out, level);
        float worst = 0.0f;
        int bad = 0;
        for (int face = 0; face < 6; ++face)
            for (int y = 0; y < s; ++y)
                for (int x = 0; x < s; ++x) {
                    const glm::vec3 n = cubeDirection(face, (x + 0.5f) / s, (y + 0.5f) / s);
                    const float expected = c + float(scale) * glm::dot(b, n);
                    const float error = std::abs(cubeTexel(out, level, face, x, y)[0] - expected);
                    worst = std::max(worst, error);
                    if (!(error <= tolerance) && ++bad <= 3)
                        ADD_FAILURE() << "level " << level << " (roughness " << roughness << ") face " << face
                                      << " texel " << x << "," << y << ": " << cubeTexel(out, level, face, x, y)[0]
                                      << ", expected " << expected;
                }
        std::printf("[prefilter linear] level %d roughness %.2f: s = %.4f, worst error %.4f\n", level, roughness,
                    scale, worst);
    }
}

// Directional albedo A + B of a white metal at n·v, tabulated at 65 points and interpolated.
double metalAlbedo(double roughness, double NoV) {
    static std::map<double, std::vector<double>> tables;
    std::vector<double>& t = tables[roughness];
    if (t.empty())
        for (int i = 0; i <= 64; ++i) {
            const reference::SpecularAlbedo ab = reference::specularAlbedo(i / 64.0, roughness, 128);
            t.push_back(ab.a + ab.b);
        }
    const double x = std::clamp(NoV, 0.0, 1.0) * 64.0;
    const int i = std::min(int(x), 63);
    return t[i] + (x - i) * (t[i + 1] - t[i]);
}

const std::filesystem::path& linearPanorama(float c, glm::vec3 b) {
    static std::filesystem::path path;
    if (path.empty()) {
        const auto dir = std::filesystem::path(::testing::TempDir()) / ("pbrender_prefilter_" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        Image pano(512, 256);
        for (int y = 0; y < pano.height; ++y)
            for (int x = 0; x < pano.width; ++x) {
                const double phi = ((x + 0.5) / pano.width - 0.5) * 2.0 * reference::kPi;  // docs/environments.md
                const double theta = (y + 0.5) / pano.height * reference::kPi;
                const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
                float* p = pano.at(x, y);
                p[0] = p[1] = p[2] = c + glm::dot(b, d);
                p[3] = 1.0f;
            }
        path = dir / "linear.exr";
        writeExr(path, pano, {}, ExrOptions{.fullFloat = true});
    }
    return path;
}

TEST(IblPrefilter, SplitSumLookupReadsTheLevelOfItsRoughness) {
    const float c = 1.0f;
    const glm::vec3 b(0.55f, 0.35f, -0.6f);
    for (float roughness : {0.3f, 0.5f, 0.9f}) {
        Scene scene = test::darkSphereScene(97);
        scene.environment.kind = EnvironmentKind::Panorama;
        scene.environment.file = linearPanorama(c, b);
        scene.render.ibl = IblMode::SplitSum;
        scene.render.view = DebugView::Specular;
        // The lookup alone: no energy compensation, no curvature-widened roughness.
        scene.render.multipleScattering = false;
        scene.render.specularAntiAliasing = false;
        MaterialOverride& m = test::material0(scene);
        m.baseColorFactor = glm::vec4(1.0f);
        m.metallicFactor = 1.0f;
        m.roughnessFactor = roughness;
        const Image image = test::render(scene);
        const CameraMatrices cam = test::cameraOf(scene, image.width, image.height);

        // docs/shading.md: mip m of L holds roughness 1 − √(1 − m/(L − 1)); r is read at mip (L − 1)·r(2 − r).
        const int levels = prefilterLevelsFor(128);  // the panorama's cube: 512 / 4
        const auto levelRoughness = [&](double level) { return 1.0 - std::sqrt(1.0 - level / (levels - 1)); };
        const double lod = (levels - 1) * roughness * (2.0 - roughness), frac = lod - std::floor(lod);
        const double s0 = reference::prefilterLinearScale(levelRoughness(std::floor(lod)));
        const double s1 = reference::prefilterLinearScale(levelRoughness(std::min(std::floor(lod) + 1, double(levels - 1))));
        const double scale = s0 + frac * (s1 - s0);
        double worst = 0.0;
        int checked = 0, bad = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const auto hit = test::sphereHit(cam, x, y, image.width, image.height);
                if (!hit) continue;
                const glm::dvec3 n = glm::normalize(glm::dvec3(*hit));
                const glm::dvec3 v = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(*hit));
                const double NoV = glm::dot(n, v);
                if (NoV < 0.3) continue;
                const glm::dvec3 r = 2.0 * NoV * n - v;
                const double expected = (c + scale * glm::dot(glm::dvec3(b), r)) * metalAlbedo(roughness, NoV);
                const double error = std::abs(test::pixel(image, x, y).g - expected);
                worst = std::max(worst, error);
                ++checked;
                if (!(error <= 0.03) && ++bad <= 3)
                    ADD_FAILURE() << "roughness " << roughness << " pixel " << x << "," << y << ": "
                                  << test::pixel(image, x, y).g << ", expected " << expected;
            }
        std::printf("[split-sum lookup] roughness %.2f (lod %.2f, s %.4f): %d pixels, worst error %.4f\n", roughness,
                    lod, scale, checked, worst);
        EXPECT_GT(checked, 2000);
    }
}

}  // namespace
