// A compressed form of a model renders like its plain form: same automatic camera, environment
// and light, compared with the project's FLIP (src/compare). The difference left is the
// compression's quantisation (positions, normals and UVs rounded to a grid), which moves edges
// by under a pixel and shifts shading slightly.
#include <gtest/gtest.h>

#include "assets/asset_root.h"
#include "compare/compare.h"
#include "render_test_util.h"

namespace {

using namespace pbr::test;

pbr::Image renderModel(const std::filesystem::path& path) {
    pbr::Scene scene;  // automatic camera, studio environment
    scene.models.push_back(gltfModel(path));
    scene.lights.push_back(pointLight({4.0f, 6.0f, 10.0f}, 1.5f, 12.0f));
    scene.render.width = 128;
    scene.render.height = 128;
    scene.render.background = pbr::BackgroundKind::Transparent;
    return render(scene);
}

// FLIP mean of candidate against reference (HDR-FLIP: both are linear renders).
double flipMean(const pbr::Image& reference, const pbr::Image& candidate) {
    pbr::compare::Tolerance tolerance;
    tolerance.flipMean = 1.0;
    return pbr::compare::compareImages(pbr::compare::makeCompareInputs(reference, candidate, true),
                                       tolerance)
        .flipStats.mean;
}

// Measured: CesiumMan glTF-Draco against glTF, FLIP mean 0.0045 at 128² (11-bit positions).
// Tolerance 0.01.
TEST(CompressedMeshes, CesiumManDracoRendersLikeThePlainForm) {
    REQUIRE_ASSETS();
    const auto models = pbr::test::assetRoot() / "models" / "CesiumMan";
    const pbr::Image plain = renderModel(models / "glTF" / "CesiumMan.gltf");
    const pbr::Image draco = renderModel(models / "glTF-Draco" / "CesiumMan.gltf");
    const double mean = flipMean(plain, draco);
    RecordProperty("flip_mean", std::to_string(mean));
    EXPECT_LT(mean, 0.01);
    EXPECT_GT(coveredPixels(draco), 128 * 128 / 20);  // not an empty frame matching an empty frame
}

// The geometry is identical up to the order of each triangle's corners (the index codec rotates
// them), which moves a few multisample edge decisions: measured FLIP mean 6e-6 at 128². Tolerance
// 1e-3.
TEST(CompressedMeshes, MeshoptRendersLikeTheUncompressedForm) {
    const auto data = std::filesystem::path(PBR_SOURCE_DIR) / "tests" / "data" / "meshopt";
    const pbr::Image plain = renderModel(data / "suzanne-quantized.gltf");
    const pbr::Image meshopt = renderModel(data / "suzanne-meshopt.gltf");
    const double mean = flipMean(plain, meshopt);
    RecordProperty("flip_mean", std::to_string(mean));
    EXPECT_LT(mean, 1e-3);
    EXPECT_GT(coveredPixels(meshopt), 128 * 128 / 20);
}

}  // namespace
