// Every glTF/GLB under <asset root>/models loads and renders under validation: one test case per
// file, so ctest -j parallelises them. A render must be finite, cover more than 1% of the image
// (transparent background) and not be one flat colour.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>

#include "assets/asset_root.h"
#include "assets/unsupported_extensions.h"
#include "core/error.h"
#include "render_test_util.h"

namespace {

namespace fs = std::filesystem;

struct ModelCase {
    std::string name;  // test-name-safe: path under models/ with non-alphanumerics as '_'
    fs::path path;     // empty: no asset root (the test skips)
};

// Readable test listings (gtest would otherwise print the struct's bytes).
void PrintTo(const ModelCase& c, std::ostream* os) { *os << (c.path.empty() ? "(no shared assets)" : c.path.string()); }

std::vector<ModelCase> sharedModels() {
    std::vector<ModelCase> cases;
    const fs::path root = pbr::test::assetRoot();
    if (!root.empty()) {
        std::set<fs::path> files;
        for (const auto& entry : fs::recursive_directory_iterator(root / "models")) {
            const std::string ext = entry.path().extension().string();
            if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.insert(entry.path());
        }
        for (const fs::path& file : files) {
            std::string name = fs::relative(file, root / "models").generic_string();
            for (char& c : name)
                if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
            cases.push_back({name, file});
        }
    }
    if (cases.empty()) cases.push_back({"NoSharedAssets", {}});
    return cases;
}

class SharedModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(SharedModel, RendersFiniteCoveredAndNotFlat) {
    const ModelCase& c = GetParam();
    if (c.path.empty())
        GTEST_SKIP() << "shared test assets not found (set PBRENDER_ASSET_ROOT to a folder with models/; "
                        "compiled-in default: " PBR_TEST_ASSET_ROOT ")";
    if (const std::string ext = pbr::test::notYetSupportedRequirement(c.path); !ext.empty()) {
        // Not supported yet: the expected outcome is a clean input error naming the extension.
        pbr::Scene scene;
        scene.models.push_back(pbr::test::gltfModel(c.path));
        try {
            pbr::test::render(scene);
            ADD_FAILURE() << c.path << " requires " << ext << " but rendered";
        } catch (const pbr::InputError& e) {
            EXPECT_THAT(e.what(), ::testing::HasSubstr("requires unsupported extension " + ext));
        }
        return;
    }
    pbr::Scene scene;  // automatic camera, studio environment
    scene.models.push_back(pbr::test::gltfModel(c.path));
    scene.lights.push_back(pbr::test::pointLight({4.0f, 6.0f, 10.0f}, 1.5f, 12.0f));
    scene.render.width = 64;
    scene.render.height = 64;
    scene.render.background = pbr::BackgroundKind::Transparent;

    const pbr::Image image = pbr::test::render(scene);
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 64);
    int nonFinite = 0;
    for (float v : image.pixels) nonFinite += !std::isfinite(v);
    EXPECT_EQ(nonFinite, 0) << "non-finite channel values in " << c.path;

    const int covered = pbr::test::coveredPixels(image);
    EXPECT_GT(covered, int(image.pixelCount() / 100)) << c.path << " covers " << covered << " pixels";

    // Not constant: covered pixels differ in colour.
    glm::vec4 lo(INFINITY), hi(-INFINITY);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 p = pbr::test::pixel(image, x, y);
            if (p.a <= 0.0f) continue;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    const glm::vec4 range = hi - lo;
    EXPECT_GT(std::max({range.r, range.g, range.b}), 1e-3f) << c.path << " rendered a flat colour";
}

INSTANTIATE_TEST_SUITE_P(Models, SharedModel, ::testing::ValuesIn(sharedModels()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
