// Material overrides applied to a loaded model: by name, by index, textures, bad addresses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/builtin_models.h"
#include "image/image_io.h"
#include "scene/scene_json.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::vector<MaterialOverride> overridesOf(const std::string& materials, const fs::path& file) {
    const json doc = json::parse(R"({"version": 1, "models": [{"builtin": "sphere-grid", "materials": )" +
                                 materials + "}]}");
    return parseScene(doc, file, {}).models[0].materials;
}

TEST(SceneMaterials, ByNameAndByIndex) {
    test::TempDir dir;
    Model grid = makeBuiltinModel("sphere-grid");
    const auto overrides = overridesOf(R"([{"name": "m0_r4", "roughness": 0.1, "alphaMode": "blend"},
                                          {"index": 3, "metallic": 0.5, "doubleSided": true,
                                           "emissive": [1, 0, 0], "emissiveStrength": 2}])",
                                       dir.path / "s.json");
    const Material before = grid.materials[4];
    applyMaterialOverrides(grid, overrides, dir.path / "s.json");
    EXPECT_EQ(grid.materials[4].name, "m0_r4");
    EXPECT_EQ(grid.materials[4].roughnessFactor, 0.1f);
    EXPECT_EQ(grid.materials[4].alphaMode, AlphaMode::Blend);
    EXPECT_EQ(grid.materials[4].metallicFactor, before.metallicFactor) << "unset stays the file's";
    EXPECT_EQ(grid.materials[3].metallicFactor, 0.5f);
    EXPECT_TRUE(grid.materials[3].doubleSided);
    EXPECT_EQ(grid.materials[3].emissiveFactor, glm::vec3(1, 0, 0));
    EXPECT_EQ(grid.materials[3].emissiveStrength, 2.0f);
}

TEST(SceneMaterials, IridescenceOverridesSetTheFilm) {
    test::TempDir dir;
    Model sphere = makeBuiltinModel("sphere");
    const auto overrides = overridesOf(R"([{"index": 0, "iridescence": 0.7, "iridescenceIor": 1.6,
                                           "iridescenceThickness": [650, 250]}])",
                                       dir.path / "s.json");
    applyMaterialOverrides(sphere, overrides, dir.path / "s.json");
    const Material::Iridescence& film = sphere.materials[0].iridescence;
    EXPECT_EQ(film.factor, 0.7f);
    EXPECT_EQ(film.ior, 1.6f);
    EXPECT_EQ(film.thicknessMinimum, 650.0f);  // [minimum, maximum], in the order given
    EXPECT_EQ(film.thicknessMaximum, 250.0f);
}

TEST(SceneMaterials, UnknownNameNamesThePointerAndListsMaterials) {
    test::TempDir dir;
    Model sphere = makeBuiltinModel("sphere");
    const auto overrides = overridesOf(R"({"m0_r1": {"roughness": 0.3}})", dir.path / "s.json");
    try {
        applyMaterialOverrides(sphere, overrides, dir.path / "s.json");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_THAT(msg, HasSubstr((dir.path / "s.json").string() + ":/models/0/materials/m0_r1: "));
        EXPECT_THAT(msg, HasSubstr("no material named 'm0_r1'"));
        EXPECT_THAT(msg, HasSubstr("did you mean 'm0_r0'?"));
        EXPECT_THAT(msg, HasSubstr("available: 0: 'm0_r0'"));
    }
}

TEST(SceneMaterials, IndexOutOfRange) {
    test::TempDir dir;
    Model sphere = makeBuiltinModel("sphere");
    const auto overrides = overridesOf(R"([{"index": 0}, {"index": 7, "roughness": 0}])", dir.path / "s.json");
    try {
        applyMaterialOverrides(sphere, overrides, dir.path / "s.json");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(":/models/0/materials/1: material index 7 out of range"));
        EXPECT_THAT(e.what(), HasSubstr("available: 0: 'm0_r0'"));
    }
}

TEST(SceneMaterials, TextureReplacementLoadsTheFile) {
    test::TempDir dir;
    Image img(3, 2, 4);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = (i % 4 == 3) ? 1.0f : 0.5f;
    writePng(dir.path / "tex.png", img, {}, {0.0f, ToneMapper::None});
    Model sphere = makeBuiltinModel("sphere");
    const size_t imagesBefore = sphere.images.size();
    const auto overrides = overridesOf(R"({"m0_r0": {"baseColorTexture": "tex.png", "normalTexture": "tex.png"}})",
                                       dir.path / "s.json");
    applyMaterialOverrides(sphere, overrides, dir.path / "s.json");
    ASSERT_EQ(sphere.images.size(), imagesBefore + 2);
    const Material& m = sphere.materials[0];
    ASSERT_TRUE(m.baseColor.present());
    ASSERT_TRUE(m.normal.present());
    const ImageData& data = sphere.images[size_t(m.baseColor.image)];
    EXPECT_EQ(data.width, 3);
    EXPECT_EQ(data.height, 2);
    ASSERT_EQ(data.rgba.size(), 3u * 2u * 4u);
    EXPECT_EQ(data.rgba[3], 255);
    EXPECT_FALSE(m.metallicRoughness.present());
}

}  // namespace
}  // namespace pbr
