// Khronos's NormalTangentTest and NormalTangentMirrorTest as the oracles they were made to be:
// each row of the model shows a cell of real geometry beside cells that fake the same shape with
// a normal map (generated tangents in NormalTangentTest; supplied and UV-mirrored tangents in the
// mirror test). With tangents, bitangent signs and the normal map's green channel handled right,
// every cell of a group shows the same normals; a flipped Y, an ignored tangent sign or a back face
// whose tangent is not flipped makes the normal-mapped cells differ (the models' READMEs; their
// reference screenshots `*_incorrect-flipped-y.png`, `*_supplied-tangents-ignored.png` show it).
//
// Rendered in the `normal` debug view (world normals, independent of lighting and environment),
// from the front and from the back (the back of these double-sided models shows the same shapes
// concave), with a narrow field of view so the cells are seen nearly head-on. Cells are found as
// the connected, roughly square regions of coverage; cells closer than half a cell width form a
// group (a row's pair or four). Compared: the mean angle between a cell's normals and the first
// cell's, pixel by pixel, over the pixels where either deviates from the flat plate by more than
// 3°. Measured: ≤ 8.1° for every group of both models from both sides (the 8-bit normal maps
// are baked from the geometry at their own resolution, and the cells are compared pixel by pixel
// without sub-pixel registration); a back face with an unflipped tangent gives 49° and 67° on the
// back views, a flipped green channel 45–67° everywhere. Tolerance 15°.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "assets/asset_root.h"
#include "image/image_io.h"
#include "image/tonemap.h"
#include "render_test_util.h"

namespace {

using namespace pbr::test;

struct Cell {
    int x0, y0, x1, y1;  // inclusive bounds
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

// Connected regions of pixels where covered(x, y) (4-neighbourhood) that are roughly square and
// not tiny: the models' cells.
std::vector<Cell> findCells(int width, int height, const std::function<bool(int, int)>& covered) {
    std::vector<int> label(size_t(width) * height, -1);
    std::vector<Cell> cells;
    std::vector<int> stack;
    for (int start = 0; start < width * height; ++start) {
        if (label[start] >= 0 || !covered(start % width, start / width)) continue;
        Cell c{width, height, -1, -1};
        int area = 0;
        stack.push_back(start);
        label[start] = int(cells.size());
        while (!stack.empty()) {
            const int p = stack.back();
            stack.pop_back();
            const int x = p % width, y = p / width;
            ++area;
            c = {std::min(c.x0, x), std::min(c.y0, y), std::max(c.x1, x), std::max(c.y1, y)};
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                const int q = ny * width + nx;
                if (label[q] >= 0 || !covered(nx, ny)) continue;
                label[q] = int(cells.size());
                stack.push_back(q);
            }
        }
        const double aspect = double(c.width()) / c.height();
        cells.push_back(area > 150 && aspect > 0.8 && aspect < 1.25 ? c : Cell{0, 0, -1, -1});
    }
    cells.erase(std::remove_if(cells.begin(), cells.end(), [](const Cell& c) { return c.x1 < 0; }), cells.end());
    return cells;
}

std::vector<Cell> coveredCells(const pbr::Image& image) {
    return findCells(image.width, image.height, [&](int x, int y) { return image.at(x, y)[3] > 0.5f; });
}

// Rows of cells, each split into groups of cells less than half a cell apart.
std::vector<std::vector<Cell>> groupsOf(std::vector<Cell> cells) {
    std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
        return std::abs(a.y0 - b.y0) > 3 ? a.y0 < b.y0 : a.x0 < b.x0;
    });
    std::vector<std::vector<Cell>> groups;
    for (size_t i = 0; i < cells.size(); ++i) {
        const bool sameGroup = i > 0 && std::abs(cells[i].y0 - cells[i - 1].y0) <= 3 &&
                               cells[i].x0 - cells[i - 1].x1 < cells[i].width() / 2;
        if (!sameGroup) groups.emplace_back();
        groups.back().push_back(cells[i]);
    }
    return groups;
}

glm::vec3 normalAt(const pbr::Image& image, int x, int y) {
    return glm::normalize(glm::vec3(pixel(image, x, y)) * 2.0f - 1.0f);
}

// Mean angle (degrees) between cell b's normals and cell a's over their shaped pixels.
double meanAngleDeg(const pbr::Image& image, const Cell& a, const Cell& b, glm::vec3 flat) {
    const int w = std::min(a.width(), b.width()), h = std::min(a.height(), b.height());
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec3 na = normalAt(image, a.x0 + x, a.y0 + y), nb = normalAt(image, b.x0 + x, b.y0 + y);
            const float cos3 = 0.99863f;
            if (glm::dot(na, flat) > cos3 && glm::dot(nb, flat) > cos3) continue;
            sum += glm::degrees(std::acos(std::clamp(glm::dot(na, nb), -1.0f, 1.0f)));
            ++n;
        }
    return n > 0 ? sum / n : 0.0;
}

struct ModelView {
    const char* model;  // under <asset root>/models
    float cameraZ;      // + front, − back
};

class NormalTangentModels : public ::testing::TestWithParam<ModelView> {};

TEST_P(NormalTangentModels, NormalMappedCellsMatchTheirGeometry) {
    const std::filesystem::path root = pbr::test::assetRoot();
    if (root.empty()) GTEST_SKIP() << "shared test assets not found (set PBRENDER_ASSET_ROOT to a folder with models/)";
    const ModelView c = GetParam();
    pbr::Scene scene = darkSphereScene(384);
    scene.models = {gltfModel(root / "models" / c.model)};
    scene.camera.position = {0.0f, -0.08f, c.cameraZ};
    scene.camera.target = {0.0f, -0.08f, 0.0f};
    scene.camera.fovDeg = 10.0f;
    scene.render.view = pbr::DebugView::Normal;
    const pbr::Image image = render(scene);

    const std::vector<std::vector<Cell>> groups = groupsOf(coveredCells(image));
    const glm::vec3 flat(0.0f, 0.0f, c.cameraZ > 0.0f ? 1.0f : -1.0f);
    int compared = 0;
    double worst = 0.0;
    for (const auto& group : groups) {
        if (group.size() < 2) continue;
        for (size_t i = 1; i < group.size(); ++i) {
            const double angle = meanAngleDeg(image, group[0], group[i], flat);
            worst = std::max(worst, angle);
            ++compared;
            EXPECT_LT(angle, 15.0) << c.model << " camera z " << c.cameraZ << ": cell at " << group[i].x0 << ","
                                  << group[i].y0 << " differs from its group's first cell at " << group[0].x0 << ","
                                  << group[0].y0 << " by " << angle << "° on average";
        }
    }
    std::printf("[normal-tangent] %s from z %+.0f: %zu groups, %d cells compared, worst mean angle %.2f°\n", c.model,
                c.cameraZ, groups.size(), compared, worst);
    EXPECT_GE(compared, 15) << "the cells were not found";
}

INSTANTIATE_TEST_SUITE_P(
    Models, NormalTangentModels,
    ::testing::Values(ModelView{"NormalTangentTest/glTF/NormalTangentTest.gltf", 14.0f},
                      ModelView{"NormalTangentTest/glTF/NormalTangentTest.gltf", -14.0f},
                      ModelView{"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", 18.0f},
                      ModelView{"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", -18.0f}),
    [](const auto& p) {
        return std::string(std::string(p.param.model).find("Mirror") != std::string::npos ? "Mirror" : "Generated") + (p.param.cameraZ > 0 ? "Front" : "Back");
    });

// The Khronos reference screenshots, as a loose check that does not depend on matching their
// viewer's environment, tone mapping or framing: the same group consistency measured in display
// colours — each cell as an 8 × 8 grid of block means, the mean absolute RGB difference (0–1)
// between a cell's blocks and its group's first cell's, averaged over all groups. The correct
// screenshots score low and the deliberately wrong ones high (measured: NormalTangentTest 0.019 vs
// flipped-Y 0.058; NormalTangentMirrorTest 0.030 vs flipped-Y 0.068 and supplied-tangents-ignored
// 0.092). pbrender's lit render (rooitou_park, an outdoor panorama with a horizon like the
// screenshots', split-sum, Khronos PBR Neutral; cells from coverage over a transparent background)
// must score closer to the correct screenshot than to every failure one: measured 0.017 and 0.032;
// with the normal map's green channel flipped 0.077 and 0.100. Reference cells are the regions
// that differ from the corner's background colour, ignoring the failure images' red borders.
double groupColourDifference(const pbr::Image& display, const std::vector<std::vector<Cell>>& groups) {
    // Each cell as an 8 × 8 grid of block means: the comparison is about where the horizon and the
    // highlights are in a cell, not about single-pixel registration between two cells.
    constexpr int kBlocks = 8;
    const auto blocks = [&](const Cell& c) {
        std::vector<glm::vec3> b(kBlocks * kBlocks, glm::vec3(0.0f));
        std::vector<int> n(b.size(), 0);
        for (int y = 0; y < c.height(); ++y)
            for (int x = 0; x < c.width(); ++x) {
                const size_t i = size_t(y * kBlocks / c.height()) * kBlocks + size_t(x * kBlocks / c.width());
                const float* p = display.at(c.x0 + x, c.y0 + y);
                b[i] += glm::vec3(p[0], p[1], p[2]);
                ++n[i];
            }
        for (size_t i = 0; i < b.size(); ++i) b[i] /= float(std::max(n[i], 1));
        return b;
    };
    double sum = 0.0;
    int pairs = 0;
    for (const auto& group : groups) {
        const std::vector<glm::vec3> first = blocks(group[0]);
        for (size_t i = 1; i < group.size(); ++i) {
            const std::vector<glm::vec3> other = blocks(group[i]);
            double d = 0.0;
            for (size_t k = 0; k < first.size(); ++k) {
                const glm::vec3 e = glm::abs(first[k] - other[k]);
                d += (e.x + e.y + e.z) / 3.0;
            }
            sum += d / double(first.size());
            ++pairs;
        }
    }
    return pairs > 0 ? sum / pairs : -1.0;
}

double screenshotScore(const std::filesystem::path& file) {
    const pbr::Image ref = pbr::readImageRaw(file);
    const float* bg = ref.at(2, 2);
    const auto cellPixel = [&](int x, int y) {
        const float* p = ref.at(x, y);
        if (p[0] > 0.67f && p[1] < 0.43f && p[2] < 0.43f) return false;  // the red emphasis borders
        return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 60.0f / 255.0f;
    };
    return groupColourDifference(ref, groupsOf(findCells(ref.width, ref.height, cellPixel)));
}

struct ScreenshotCase {
    const char* model;
    float cameraZ;
    const char* correct;
    std::vector<const char*> failures;
};

TEST(NormalTangentScreenshots, RenderIsCloserToTheCorrectScreenshotThanToTheFailures) {
    const std::filesystem::path root = pbr::test::assetRoot();
    if (root.empty()) GTEST_SKIP() << "shared test assets not found (set PBRENDER_ASSET_ROOT to a folder with models/)";
    const std::vector<ScreenshotCase> cases = {
        {"NormalTangentTest/glTF/NormalTangentTest.gltf", 14.0f, "NormalTangentTest_screenshot-larger.png",
         {"NormalTangentTest_incorrect-flipped-y.png"}},
        {"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", 18.0f, "NormalTangentMirrorTest_screenshot-larger.png",
         {"NormalTangentMirrorTest_incorrect-flipped-y.png", "NormalTangentMirrorTest_supplied-tangents-ignored.png"}}};
    for (const ScreenshotCase& c : cases) {
        pbr::Scene scene = darkSphereScene(384);
        scene.models = {gltfModel(root / "models" / c.model)};
        scene.camera.position = {0.0f, -0.08f, c.cameraZ};
        scene.camera.target = {0.0f, -0.08f, 0.0f};
        scene.camera.fovDeg = 10.0f;
        scene.environment.kind = pbr::EnvironmentKind::Panorama;
        scene.environment.file = root / "environments" / "rooitou_park_1k.hdr";  // grass and sky: a horizon
        scene.render.ibl = pbr::IblMode::SplitSum;
        const pbr::Image linear = render(scene);
        const pbr::Image display = pbr::toDisplay(linear, 0.0f, pbr::ToneMapper::Neutral);
        const double ours = groupColourDifference(display, groupsOf(coveredCells(linear)));
        const double correct = screenshotScore(root / "references" / c.correct);
        std::printf("[screenshots] %s: pbrender %.4f, %s %.4f", c.model, ours, c.correct, correct);
        ASSERT_GE(correct, 0.0) << "no cells found in " << c.correct;
        for (const char* failure : c.failures) {
            const double wrong = screenshotScore(root / "references" / failure);
            std::printf(", %s %.4f", failure, wrong);
            ASSERT_GT(wrong, correct) << "the metric must tell " << failure << " from " << c.correct;
            EXPECT_LT(std::abs(ours - correct), std::abs(ours - wrong))
                << c.model << ": closer to " << failure << " than to " << c.correct;
        }
        std::printf("\n");
    }
}

}  // namespace
