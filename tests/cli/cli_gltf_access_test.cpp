// The glTF file-access policy (docs/gltf-support.md): buffer and image URIs stay inside the
// model's folder tree unless --allow-external-paths; data URIs are decoded with bounds checks.
#include <gtest/gtest.h>

#include "cli/gltf_text.h"
#include "cli/run_pbrender.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class CliGltfAccess : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = freshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_ / "model");
        std::ofstream(dir_ / "outside.bin", std::ios::binary) << triangleBytes();
        std::ofstream(dir_ / "scene.json")
            << R"({"version": 1, "render": {"width": 32, "height": 32, "msaa": 1},
            "models": [{"path": "model/m.gltf"}]})";
    }
    // The triangle with its buffer read from `uri`.
    void writeModel(const std::string& uri) const {
        json g = triangleGltf();
        g["buffers"][0]["uri"] = uri;
        std::ofstream(dir_ / "model/m.gltf") << g.dump();
    }
    RunResult render(const std::string& flags = "") const {
        return runPbrender("render '" + (dir_ / "scene.json").string() + "' -o '" +
                           (dir_ / "a.png").string() + "' " + flags);
    }
    void expectRefused(const std::vector<std::string>& parts) const {
        const RunResult r = render();
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_TRUE(contains(r.err, (dir_ / "model/m.gltf").string())) << r.err;
        for (const std::string& part : parts)
            EXPECT_TRUE(contains(r.err, part)) << part << "\n" << r.err;
        EXPECT_FALSE(fs::exists(dir_ / "a.png"));
    }
    fs::path dir_;
};

TEST_F(CliGltfAccess, ParentFolderUriIsRefusedUnlessAllowed) {
    writeModel("../outside.bin");
    expectRefused({"buffers[0].uri '../outside.bin' leads out of the model's folder",
                   "--allow-external-paths"});
    const RunResult r = render("--allow-external-paths");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "a.png"));
}

TEST_F(CliGltfAccess, AbsolutePathsSchemesAndEncodedDotsAreRefused) {
    writeModel((dir_ / "outside.bin").string());
    expectRefused({"buffers[0].uri", "is an absolute path"});
    writeModel("file://" + (dir_ / "outside.bin").string());
    expectRefused({"buffers[0].uri", "is a URI with a scheme ('file:')"});
    writeModel("..%2Foutside.bin");
    expectRefused({"buffers[0].uri '..%2Foutside.bin' leads out of the model's folder"});
}

TEST_F(CliGltfAccess, ImageUriOutsideTheFolderIsRefused) {
    json g = triangleGltf();
    g["images"] = {{{"uri", "../../secret.png"}}};
    g["textures"] = {{{"source", 0}}};
    g["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    g["meshes"][0]["primitives"][0]["material"] = 0;
    std::ofstream(dir_ / "model/m.gltf") << g.dump();
    expectRefused({"images[0].uri '../../secret.png' leads out of the model's folder"});
}

TEST_F(CliGltfAccess, SymbolicLinkLeadingOutIsRefused) {
    fs::create_symlink(dir_ / "outside.bin", dir_ / "model/link.bin");
    writeModel("link.bin");
    expectRefused({"link.bin", "outside the model's folder", "--allow-external-paths"});
}

TEST_F(CliGltfAccess, FilesInsideTheFolderTreeAreRead) {
    fs::create_directories(dir_ / "model/data");
    fs::copy_file(dir_ / "outside.bin", dir_ / "model/data/tri.bin");
    writeModel("data/../data/tri.bin");
    const RunResult r = render();
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(CliGltfAccess, DataUriShorterThanItsByteLengthIsBadInput) {
    json g = triangleGltf();
    g["buffers"][0]["byteLength"] = 4096;
    std::ofstream(dir_ / "model/m.gltf") << g.dump();
    expectRefused({"buffers[0].uri: the data URI holds 44 bytes, byteLength says 4096"});
}

}  // namespace
