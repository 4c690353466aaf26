// `pbrender info` and device selection.
#include <gtest/gtest.h>

#include "cli/gltf_text.h"
#include "cli/run_pbrender.h"

namespace {

TEST(CliDevice, InfoListsLavapipeAndLibraries) {
    const RunResult r = runPbrender("info");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "llvmpipe")) << r.out;
    EXPECT_TRUE(contains(r.out, "* 0:")) << "the chosen device is marked\n" << r.out;
    for (const char* lib : {"openimageio", "vulkan-loader", "glm", "cli11", "nlohmann-json"})
        EXPECT_TRUE(contains(r.out, lib)) << lib;
}

TEST(CliDevice, InfoJsonIsMachineReadable) {
    const RunResult r = runPbrender("info --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "\"devices\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"selected\": true")) << r.out;
}

TEST(CliDevice, SelectByIndexAndName) {
    EXPECT_EQ(runPbrender("info --device 0").exitCode, 0);
    EXPECT_EQ(runPbrender("info --device LLVMPIPE").exitCode, 0);  // case-insensitive substring
}

TEST(CliDevice, UnknownDeviceListsTheDevicesFound) {
    for (const char* sel : {"7", "no-such-gpu"}) {
        const RunResult r = runPbrender(std::string("info --device ") + sel);
        EXPECT_EQ(r.exitCode, 2) << sel;
        EXPECT_TRUE(contains(r.err, "no Vulkan device matches")) << r.err;
        EXPECT_TRUE(contains(r.err, "llvmpipe")) << r.err;
    }
}

TEST(CliDevice, MissingDriverNamesThePackage) {
    // Point the loader at no driver at all (both the old and the new variable names).
    const RunResult r = runPbrender("info", "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "no Vulkan driver")) << r.err;
    EXPECT_TRUE(contains(r.err, "mesa-vulkan-drivers")) << r.err;
}

}  // namespace

namespace {

// `info --model`: what a file holds, without a device; variants and material layers by name.
TEST(CliInfoModel, ListsMaterialsLayersAndVariants) {
    nlohmann::json doc = triangleGltf();
    doc["materials"] = {{{"name", "paint"}, {"extensions", {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1}}}}}},
                        {{"name", "matte"}},
                        {{"name", "brushed"}, {"extensions", {{"KHR_materials_anisotropy", {{"anisotropyStrength", 0.5}}}}}},
                        {{"name", "oil"}, {"extensions", {{"KHR_materials_iridescence", {{"iridescenceFactor", 1}}}}}}};
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    doc["meshes"][0]["primitives"][0]["extensions"] = {
        {"KHR_materials_variants", {{"mappings", {{{"material", 1}, {"variants", {1}}}}}}}};
    doc["extensions"] = {{"KHR_materials_variants", {{"variants", {{{"name", "Glossy"}}, {{"name", "Matte"}}}}}}};
    doc["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_anisotropy", "KHR_materials_iridescence",
                             "KHR_materials_variants"};
    const auto file = writeText(freshTempDir("info-model") / "car.gltf", doc.dump());
    const RunResult r = runPbrender("info --model " + file.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "0: 'paint' (clearcoat)")) << r.out;
    EXPECT_TRUE(contains(r.out, "1: 'matte'\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "2: 'brushed' (anisotropy)")) << r.out;
    EXPECT_TRUE(contains(r.out, "3: 'oil' (iridescence)")) << r.out;
    EXPECT_TRUE(contains(r.out, "variants    Glossy, Matte")) << r.out;
    const RunResult json = runPbrender("info --json --model " + file.string());
    ASSERT_EQ(json.exitCode, 0) << json.err;
    EXPECT_EQ(nlohmann::json::parse(json.out)["variants"], nlohmann::json({"Glossy", "Matte"}));
    const RunResult missing = runPbrender("info --model " + (file.parent_path() / "none.gltf").string());
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(contains(missing.err, "none.gltf: no such file")) << missing.err;
}

// `info --model` and `render` on a format read through Assimp; a bad one is exit 2 with no output.
TEST(CliInfoModel, ReadsOtherFormatsThroughAssimp) {
    const std::string data = std::string(PBR_SOURCE_DIR) + "/tests/data/assimp/";
    const RunResult r = runPbrender("info --model " + data + "cube.obj");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "2 meshes, 2 primitives, 2 instances, 12 triangles")) << r.out;
    EXPECT_TRUE(contains(r.out, "0: 'metal'")) << r.out;
    const auto dir = freshTempDir("info-model-assimp");
    const auto bad = writeText(dir / "broken.ply", "ply\nformat ascii 1.0\nelement vertex x\nend_header\n");
    const auto scene = writeText(dir / "s.json", R"({"version": 1, "models": [{"path": "broken.ply"}]})");
    const RunResult render = runPbrender("render " + scene.string() + " --width 16 --height 16 -o " + (dir / "out.png").string());
    EXPECT_EQ(render.exitCode, 2);
    EXPECT_TRUE(contains(render.err, bad.string() + ": cannot be read by Assimp")) << render.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

}  // namespace
