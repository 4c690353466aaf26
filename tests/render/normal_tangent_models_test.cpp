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
#include <vector>

#include "assets/asset_root.h"
#include "render_test_util.h"

namespace {

using namespace pbr::test;

struct Cell {
    int x0, y0, x1, y1;  // inclusive bounds
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

// Connected regions of covered pixels (4-neighbourhood) that are roughly square and not tiny.
std::vector<Cell> findCells(const pbr::Image& image) {
    std::vector<int> label(image.pixelCount(), -1);
    std::vector<Cell> cells;
    std::vector<int> stack;
    for (int start = 0; start < int(image.pixelCount()); ++start) {
        if (label[start] >= 0 || image.pixels[size_t(start) * 4 + 3] <= 0.5f) continue;
        Cell c{image.width, image.height, -1, -1};
        int area = 0;
        stack.push_back(start);
        label[start] = int(cells.size());
        while (!stack.empty()) {
            const int p = stack.back();
            stack.pop_back();
            const int x = p % image.width, y = p / image.width;
            ++area;
            c = {std::min(c.x0, x), std::min(c.y0, y), std::max(c.x1, x), std::max(c.y1, y)};
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
                const int q = ny * image.width + nx;
                if (label[q] >= 0 || image.pixels[size_t(q) * 4 + 3] <= 0.5f) continue;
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

    const std::vector<std::vector<Cell>> groups = groupsOf(findCells(image));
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

}  // namespace
