// render.supersample: the tiled, filtered render must equal what supersampling means — the same
// frame rendered whole at s× the size and reduced by the filter — independently of the tiling
// (src/render/supersample.h): here a box filter and a plain average computed in the test.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

// A lit, rough-metal sphere over a transparent background, in a frame wider than one tile
// (256 output pixels) so the render is assembled from tiles, with an edge tile.
pbr::Scene litSphere(int width, int height) {
    pbr::Scene scene = darkSphereScene();
    scene.render.width = width;
    scene.render.height = height;
    scene.lights = {pointLight({2.0f, 3.0f, 4.0f}, 3.0f, 4.0f)};
    pbr::MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(0.9f, 0.6f, 0.3f, 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.25f;
    return scene;
}

TEST(Supersample, BoxFilteredTilesEqualTheAverageOfAWholeLargerRender) {
    constexpr int kWidth = 300, kHeight = 120, kFactor = 2;
    pbr::Scene tiled = litSphere(kWidth, kHeight);
    tiled.render.supersample = kFactor;
    tiled.render.filter = pbr::PixelFilter::Box;
    const pbr::Image got = render(tiled);
    const pbr::Image large = render(litSphere(kWidth * kFactor, kHeight * kFactor));
    ASSERT_EQ(got.width, kWidth);
    ASSERT_EQ(got.height, kHeight);

    int off = 0;
    double sumError = 0.0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            glm::vec4 mean(0.0f);
            for (int j = 0; j < kFactor; ++j)
                for (int i = 0; i < kFactor; ++i) mean += pixel(large, x * kFactor + i, y * kFactor + j);
            mean /= float(kFactor * kFactor);
            const glm::vec4 p = pixel(got, x, y);
            for (int c = 0; c < 4; ++c) {
                const double e = std::abs(p[c] - mean[c]);
                sumError += e;
                // Silhouette samples may flip between the two rasterisations (the tile's camera is
                // the frame's, cropped, so vertices land ~1e-6 px apart): a quarter of a sample.
                if (e > 1e-3 + 1e-3 * std::abs(mean[c]) && ++off <= 5 && e > 0.3)
                    ADD_FAILURE() << "pixel " << x << "," << y << " channel " << c << ": " << p[c] << ", average "
                                  << mean[c];
            }
        }
    const double meanError = sumError / (double(kWidth) * kHeight * 4);
    std::printf("[supersample] %d of %d pixel channels off by > 0.1%%, mean error %.2e\n", off, kWidth * kHeight * 4,
                meanError);
    EXPECT_LT(off, kWidth * kHeight * 4 / 200) << "more than 0.5% of pixel channels differ";
    EXPECT_LT(meanError, 2e-4);
    EXPECT_GT(coveredPixels(got), 2000) << "the sphere must be in the frame";
}

// The filters are normalised: a flat field stays flat and keeps its value, tiles included.
TEST(Supersample, EveryFilterKeepsAUniformBackgroundExactly) {
    for (pbr::PixelFilter filter : {pbr::PixelFilter::BlackmanHarris, pbr::PixelFilter::Mitchell, pbr::PixelFilter::Box}) {
        pbr::Scene scene = darkSphereScene(17);
        scene.models.clear();
        scene.render.width = 270;
        scene.render.height = 20;
        scene.render.background = pbr::BackgroundKind::Color;
        scene.render.backgroundColor = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
        scene.render.supersample = 3;
        scene.render.filter = filter;
        const pbr::Image image = render(scene);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const glm::vec4 p = pixel(image, x, y);
                ASSERT_NEAR(p.r, 0.25f, 1e-5f) << int(filter) << " at " << x << "," << y;
                ASSERT_NEAR(p.g, 0.5f, 1e-5f) << int(filter) << " at " << x << "," << y;
                ASSERT_NEAR(p.b, 0.75f, 1e-5f) << int(filter) << " at " << x << "," << y;
            }
    }
}

// A wider filter blurs an edge over more pixels: Mitchell (4 px) clearly; Blackman-Harris at
// Cycles' 1.5 px tapers to ~0 past ±0.6 px, so it is barely wider than the box.
TEST(Supersample, FiltersWidenAnEdgeByTheirWidth) {
    auto edgePixels = [](pbr::PixelFilter filter) {
        pbr::Scene scene = litSphere(129, 129);
        scene.render.supersample = 4;
        scene.render.filter = filter;
        const pbr::Image image = render(scene);
        int partial = 0;  // neither background nor fully covered
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float a = pixel(image, x, y).a;
                if (a > 0.01f && a < 0.99f) ++partial;
            }
        return partial;
    };
    const int box = edgePixels(pbr::PixelFilter::Box), bh = edgePixels(pbr::PixelFilter::BlackmanHarris),
              mitchell = edgePixels(pbr::PixelFilter::Mitchell);
    std::printf("[supersample] partially covered pixels: box %d, blackman-harris %d, mitchell %d\n", box, bh, mitchell);
    EXPECT_GE(bh, box);
    EXPECT_GT(mitchell, box + box / 4);
}

}  // namespace
