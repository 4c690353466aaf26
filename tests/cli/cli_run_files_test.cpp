// Outputs never destroy inputs: a NUL cannot cut an output path short, no output may be a file
// the same run reads (scene, model, texture, panorama, compared image), and no two outputs of a
// run may name the same file. Each case: exit 2, a message naming both, the input unchanged.
#include <gtest/gtest.h>

#include "cli/gltf_text.h"
#include "cli/run_pbrender.h"

namespace fs = std::filesystem;

namespace {

class CliRunFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = freshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
        writeText(dir_ / "victim.txt", "precious");
    }
    std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }
    fs::path scene(const std::string& body) const {
        return writeText(
            dir_ / "scene.json",
            R"({"version": 1, "render": {"width": 16, "height": 16, "msaa": 1})" + body + "}");
    }
    // A PNG to use as an input (texture, panorama, compared image).
    fs::path makePng(const std::string& name) const {
        const fs::path png = dir_ / name;
        EXPECT_EQ(runPbrender("render --width 8 --height 8 --msaa 1 -o " + q(png)).exitCode, 0);
        return png;
    }
    // Expects exit 2 with every part in the message, and `input` still holding `before`.
    void refused(const std::string& args, const std::vector<std::string>& parts,
                 const fs::path& input, const std::string& before) {
        const RunResult r = runPbrender(args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
        for (const std::string& part : parts)
            EXPECT_TRUE(contains(r.err, part)) << part << "\n" << r.err;
        EXPECT_EQ(readFile(input), before) << input << " was overwritten by: " << args;
    }
    fs::path dir_;
};

TEST_F(CliRunFiles, NulInASceneOutputIsRejectedNotCutShort) {
    const fs::path s = scene(R"(, "output": "victim.txt\u0000.png")");
    refused("render " + q(s), {"scene.json:/output", "NUL"}, dir_ / "victim.txt", "precious");
    refused("render " + q(s) + " --dump-scene", {"scene.json:/output", "NUL"}, dir_ / "victim.txt",
            "precious");
}

TEST_F(CliRunFiles, NulInASetOrAModelPathIsRejected) {
    const fs::path s = scene("");
    refused("render " + q(s) + R"( --set 'output="victim.txt\u0000.png"')",
            {"--set 1", "/output", "NUL"}, dir_ / "victim.txt", "precious");
    refused("render " + q(s) + R"( --set 'models=[{"path": "victim.txt\u0000.gltf"}]' -o )" +
                q(dir_ / "a.png"),
            {"/models/0/path", "NUL"}, dir_ / "victim.txt", "precious");
    EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST_F(CliRunFiles, StatsCannotOverwriteTheSceneOrAnImageOutput) {
    const fs::path s = scene("");
    const std::string before = readFile(s);
    refused("render " + q(s) + " -o " + q(dir_ / "a.png") + " --stats " + q(s),
            {"--stats", "is also the scene file"}, s, before);
    const RunResult r = runPbrender("render " + q(s) + " -o " + q(dir_ / "a.png") + " --stats " +
                                    q(dir_ / "a.png"));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(
        contains(r.err, "--stats " + (dir_ / "a.png").string() + ": is the same file as -o"))
        << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST_F(CliRunFiles, TwoOutputsNamingOneFileAreRefused) {
    const fs::path s = scene("");
    RunResult r = runPbrender("render " + q(s) + " -o " + q(dir_ / "a.png") + " -o " +
                              q(dir_ / "sub/../a.png"));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "is the same file as -o")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "a.png"));
    writeText(s, R"({"version": 1, "output": ["b.png", "./b.png"]})");
    r = runPbrender("render " + q(s));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "scene.json:/output")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "b.png"));
}

TEST_F(CliRunFiles, OutputThatIsThePanoramaOrATextureIsRefused) {
    const fs::path pano = makePng("pano.png");
    const std::string panoBytes = readFile(pano);
    const fs::path s = scene(R"(, "environment": {"type": "panorama", "file": "pano.png"})");
    refused("render " + q(s) + " -o " + q(pano),
            {"-o " + pano.string(), "scene.json:/environment/file"}, pano, panoBytes);
    // Through a symbolic link: the identity of the file counts, not its name.
    fs::create_symlink(pano, dir_ / "link.png");
    refused("render " + q(s) + " -o " + q(dir_ / "link.png"), {"scene.json:/environment/file"},
            pano, panoBytes);

    const fs::path tex = makePng("tex.png");
    const std::string texBytes = readFile(tex);
    writeText(s, R"({"version": 1, "models": [{"builtin": "sphere", "materials": [{"index": 0,
                 "baseColorTexture": "tex.png"}]}], "output": "tex.png"})");
    refused("render " + q(s), {"scene.json:/output", "baseColorTexture"}, tex, texBytes);
}

TEST_F(CliRunFiles, OutputThatIsAFileOfTheGltfIsRefused) {
    const fs::path tex = makePng("t.png");
    const std::string texBytes = readFile(tex);
    nlohmann::json gltf = triangleGltf();
    gltf["images"] = {{{"uri", "t.png"}}};
    gltf["textures"] = {{{"source", 0}}};
    gltf["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    gltf["meshes"][0]["primitives"][0]["material"] = 0;
    writeText(dir_ / "m.gltf", gltf.dump());
    const fs::path s = scene(R"(, "models": [{"path": "m.gltf"}])");
    refused("render " + q(s) + " -o " + q(tex),
            {"-o " + tex.string(), "a file of model 0 (m.gltf)"}, tex, texBytes);
    const std::string model = readFile(dir_ / "m.gltf");
    refused("render " + q(s) + " --stats " + q(dir_ / "m.gltf") + " -o " + q(dir_ / "a.png"),
            {"--stats", "/models/0/path"}, dir_ / "m.gltf", model);
}

TEST_F(CliRunFiles, CompareOutputsCannotOverwriteAnInputImage) {
    const fs::path ref = makePng("ref.png");
    const fs::path cand = makePng("cand.png");
    const std::string refBytes = readFile(ref);
    for (const char* flag : {"--diff", "--diff-abs", "--report", "--junit"}) {
        const std::string target =
            std::string(flag) == "--report" || std::string(flag) == "--junit" ? q(cand) : q(ref);
        const RunResult r =
            runPbrender("compare " + q(ref) + " " + q(cand) + " " + flag + " " + target);
        EXPECT_EQ(r.exitCode, 2) << flag << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, flag)) << r.err;
        EXPECT_TRUE(contains(r.err, "an input of this run")) << r.err;
    }
    EXPECT_EQ(readFile(ref), refBytes);
}

}  // namespace
