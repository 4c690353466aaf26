// Bad input through the executable: exit 2, the value's origin (file pointer, --set N, flag) and
// location in the message, never a library's raw exception text.
#include <gtest/gtest.h>

#include "cli/run_pbrender.h"

namespace fs = std::filesystem;

namespace {

class CliErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = freshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
        scene_ =
            writeText(dir_ / "scene.json", R"({"version": 1, "camera": {"fov": 40}})").string();
    }
    // Runs `args`; expects exit 2, nothing on stdout and no raw library exception.
    std::string badInput(const std::string& args) {
        const RunResult r = runPbrender(args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
        EXPECT_FALSE(contains(r.err, "json.exception")) << r.err;
        return r.err;
    }
    fs::path dir_;
    std::string scene_;
};

TEST_F(CliErrors, BadSetIsBlamedOnTheSetNotTheFile) {
    const std::string err =
        badInput("render '" + scene_ + "' --set render.width=64 --set camera.fov=abc --dump-scene");
    EXPECT_TRUE(contains(
        err, "--set 2 'camera.fov=abc': /camera/fov: expected a number, got string \"abc\""))
        << err;
    EXPECT_FALSE(contains(err, "scene.json:/camera/fov")) << "the file says 40\n" << err;
}

TEST_F(CliErrors, BadShortcutFlagIsBlamedOnTheFlag) {
    const std::string err =
        badInput("render '" + scene_ + "' --tonemap filmic -o '" + (dir_ / "a.png").string() + "'");
    EXPECT_TRUE(contains(err, "--tonemap filmic: /render/tonemap: unknown tone mapper 'filmic'"))
        << err;
    EXPECT_FALSE(contains(err, "scene.json:/render")) << err;
    EXPECT_TRUE(contains(badInput("render --msaa 3 --dump-scene"), "--msaa 3: /render/msaa"));
}

TEST_F(CliErrors, MalformedSetValueIsAnError) {
    const std::string err = badInput("render '" + scene_ + "' --set 'lights=[1,2' --dump-scene");
    EXPECT_TRUE(contains(err, "--set 1 'lights=[1,2': value '[1,2' is not valid JSON")) << err;
}

TEST_F(CliErrors, NumberOverflowInASceneIsBadInputWithALocation) {
    const std::string big =
        writeText(dir_ / "big.json", "{\"version\": 1,\n\"ambient\": 1e999}").string();
    const std::string err = badInput("render '" + big + "' --dump-scene");
    EXPECT_TRUE(contains(err, "big.json:/ambient: number '1e999' does not fit a double")) << err;
    EXPECT_TRUE(contains(err, "line 2, column 12")) << err;
    EXPECT_TRUE(contains(badInput("validate '" + big + "'"), "big.json:/ambient"));
}

TEST_F(CliErrors, ModelThatIsJsonButNotGltfIsBadInput) {
    writeText(dir_ / "not.gltf", R"({"version": 1})");
    writeText(dir_ / "broken.gltf", "{\"asset\": {\"version\": \"2.0\"},\n \"nodes\": [}");
    writeText(dir_ / "huge.gltf",
              R"({"asset": {"version": "2.0"}, "nodes": [{"translation": [1e999, 0, 0]}]})");
    const std::pair<const char*, const char*> cases[] = {
        {"not.gltf", "not.gltf: not a glTF 2.0 file"},
        {"broken.gltf", "broken.gltf:2:12: syntax error"},
        {"huge.gltf", "huge.gltf:/nodes/0/translation/0: number '1e999' does not fit a double"},
    };
    for (const auto& [model, expected] : cases) {
        const std::string s =
            writeText(dir_ / "m.json",
                      std::string(R"({"version": 1, "models": [{"path": ")") + model + "\"}]}")
                .string();
        const std::string err =
            badInput("render '" + s + "' -o '" + (dir_ / "a.png").string() + "'");
        EXPECT_TRUE(contains(err, expected)) << err;
    }
    EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST_F(CliErrors, ToleranceFileTypoSuggestsTheKeyAndOverflowIsLocated) {
    const std::string png = (dir_ / "a.png").string();
    ASSERT_EQ(runPbrender("render --width 8 --height 8 --msaa 1 -o '" + png + "'").exitCode, 0);
    writeText(dir_ / "tol.json", R"({"fail_fracton": 0.01})");
    std::string err = badInput("compare '" + png + "' '" + png + "' --tolerance '" +
                               (dir_ / "tol.json").string() + "'");
    EXPECT_TRUE(contains(err,
                         "tol.json:/fail_fracton: unknown tolerance key 'fail_fracton' (did you "
                         "mean 'fail_fraction'?)"))
        << err;
    writeText(dir_ / "tol.json", R"({"threshold": 1e999})");
    err = badInput("compare '" + png + "' '" + png + "' --tolerance '" +
                   (dir_ / "tol.json").string() + "'");
    EXPECT_TRUE(contains(err, "tol.json:/threshold: number '1e999' does not fit a double")) << err;
}

}  // namespace
