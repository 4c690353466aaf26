// --dump-scene writes the camera a render would use (automatic and glTF cameras resolved to
// look-at, camera.orbit kept) and the -o outputs; the dump renders the same image. camera.fill /
// camera.distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/run_pbrender.h"
#include "image/image_io.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json dump(const std::string& args) {
    const RunResult r = runPbrender("render " + args + " --dump-scene");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return json::parse(r.out);
}

float distance(const json& camera) {
    float d2 = 0;
    for (int i = 0; i < 3; ++i)
        d2 += std::pow(camera["position"][i].get<float>() - camera["target"][i].get<float>(), 2.0f);
    return std::sqrt(d2);
}

float maxDifference(const fs::path& a, const fs::path& b) {
    const pbr::Image x = pbr::readImage(a), y = pbr::readImage(b);
    EXPECT_EQ(x.pixels.size(), y.pixels.size());
    float worst = 0;
    for (size_t i = 0; i < x.pixels.size() && i < y.pixels.size(); ++i)
        worst = std::max(worst, std::abs(x.pixels[i] - y.pixels[i]));
    return worst;
}

// One triangle and a perspective camera 3 units in front of it, looking down -Z.
constexpr const char* kGltfWithCamera = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.5, "zfar": 20}}],
  "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.5, 0, 3]}],
  "scenes": [{"nodes": [0, 1]}]
})";

TEST(CliDumpScene, AutomaticCameraAndOutputsAreWrittenAndRenderTheSame) {
    const auto dir = freshTempDir("dumpauto");
    const json d = dump("--width 24 --height 24 -o " + shellQuoted(dir / "x.exr") + " -o rel.png");
    ASSERT_TRUE(d["camera"].contains("position")) << d["camera"];
    ASSERT_TRUE(d["camera"].contains("target"));
    EXPECT_EQ(d["camera"]["fov"], 45.0);
    ASSERT_EQ(d["output"].size(), 2u);
    EXPECT_EQ(d["output"][0], (dir / "x.exr").string());
    EXPECT_EQ(d["output"][1], (fs::current_path() / "rel.png").string())
        << "relative to the working folder";
    std::ofstream(dir / "dumped.json") << d.dump(2);
    const std::string common = " --msaa 1 --ibl off -o ";
    ASSERT_EQ(
        runPbrender("render --width 24 --height 24" + common + shellQuoted(dir / "auto.exr")).exitCode,
        0);
    ASSERT_EQ(
        runPbrender("render " + shellQuoted(dir / "dumped.json") + common + shellQuoted(dir / "dumped.exr"))
            .exitCode,
        0);
    EXPECT_LE(maxDifference(dir / "auto.exr", dir / "dumped.exr"), 1e-3f);
}

TEST(CliDumpScene, FovAloneReframesDistanceAndFillZoom) {
    // Square image: the automatic distance is radius / sin(fov / 2) x 1.05, so fov changes the
    // distance and the model keeps its size.
    const float d45 = distance(dump("")["camera"]);
    const float d20 = distance(dump("--set camera.fov=20")["camera"]);
    const float pi = 3.14159265f;
    EXPECT_NEAR(d20 / d45, std::sin(22.5f * pi / 180) / std::sin(10.0f * pi / 180), 1e-4f);
    // camera.distance fixes it: fov then zooms like a lens.
    EXPECT_NEAR(distance(dump("--set camera.distance=6")["camera"]), 6.0f, 1e-5f);
    const json fixed20 = dump("--set camera.distance=6 --set camera.fov=20")["camera"];
    EXPECT_NEAR(distance(fixed20), 6.0f, 1e-5f);
    EXPECT_EQ(fixed20["fov"], 20.0);
    // camera.fill scales the framing: 1 = touching the frame (the default keeps a 5% margin).
    EXPECT_NEAR(d45 / distance(dump("--set camera.fill=1")["camera"]), 1.05f, 1e-4f);
    EXPECT_NEAR(distance(dump("--set camera.fill=2")["camera"]) * 2.0f * 1.05f, d45, 1e-3f);
}

TEST(CliDumpScene, FillAndDistanceAreOnlyForTheAutomaticCamera) {
    const RunResult both =
        runPbrender("render --set camera.fill=1 --set camera.distance=3 --dump-scene");
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_NE(both.err.find("give 'fill' or 'distance', not both"), std::string::npos) << both.err;
    const RunResult lookAt =
        runPbrender("render --set 'camera.position=[0,0,5]' --set camera.fill=1 --dump-scene");
    EXPECT_EQ(lookAt.exitCode, 2);
    EXPECT_NE(lookAt.err.find("'fill' is for the automatic camera"), std::string::npos)
        << lookAt.err;
    EXPECT_EQ(runPbrender("render --set camera.fill=0 --dump-scene").exitCode, 2);
}

TEST(CliDumpScene, GltfCameraBecomesItsLookAt) {
    const auto dir = freshTempDir("dumpgltf");
    std::ofstream(dir / "cam.gltf") << kGltfWithCamera;
    std::ofstream(dir / "scene.json")
        << R"({"version": 1, "models": [{"path": "cam.gltf"}], "camera": {"gltf": 0},
        "environment": {"type": "uniform", "color": [0.2, 0.3, 0.4]}, "render": {"width": 24, "height": 24, "msaa": 1}})";
    const json c = dump(shellQuoted(dir / "scene.json"))["camera"];
    EXPECT_EQ(c["position"], json::array({0.5, 0.0, 3.0})) << c;
    EXPECT_EQ(c["target"], json::array({0.5, 0.0, 0.0})) << "the triangle's depth along -Z";
    EXPECT_NEAR(c["fov"].get<double>(), 0.8 * 180 / 3.14159265358979, 1e-4);
    EXPECT_NEAR(c["near"].get<double>(), 0.5, 1e-6);
    EXPECT_NEAR(c["far"].get<double>(), 20.0, 1e-6);
    json d = dump(shellQuoted(dir / "scene.json"));
    std::ofstream(dir / "dumped.json") << d.dump(2);
    ASSERT_EQ(runPbrender("render " + shellQuoted(dir / "scene.json") + " -o " + shellQuoted(dir / "a.exr"))
                  .exitCode,
              0);
    ASSERT_EQ(runPbrender("render " + shellQuoted(dir / "dumped.json") + " -o " + shellQuoted(dir / "b.exr"))
                  .exitCode,
              0);
    EXPECT_LE(maxDifference(dir / "a.exr", dir / "b.exr"), 1e-3f);
    const pbr::Image b = pbr::readImage(dir / "b.exr");
    const auto [lo, hi] = std::minmax_element(b.pixels.begin(), b.pixels.end());
    EXPECT_GT(*hi - *lo, 0.05f) << "the triangle must be in view, not only the environment";
}

TEST(CliDumpScene, OrbitOfTheAutomaticCameraIsKept) {
    const auto dir = freshTempDir("dumporbit");
    std::ofstream(dir / "orbit.json") << R"({"version": 1,
      "models": [{"builtin": "sphere"}, {"builtin": "sphere", "transform": {"translation": [1.5, 0, 0]}}],
      "camera": {"orbit": 70}, "render": {"width": 16, "height": 16, "msaa": 1, "ibl": "off"}})";
    const json d = dump(shellQuoted(dir / "orbit.json"));
    EXPECT_EQ(d["camera"]["orbit"], 70.0) << d["camera"];
    ASSERT_TRUE(d["camera"].contains("position")) << d["camera"];
    std::ofstream(dir / "dumped.json") << d.dump(2);
    for (const char* name : {"orbit", "dumped"})
        ASSERT_EQ(runPbrender("render " + shellQuoted(dir / (name + std::string(".json"))) + " -o " +
                              shellQuoted(dir / (name + std::string(".exr"))))
                      .exitCode,
                  0);
    EXPECT_LE(maxDifference(dir / "orbit.exr", dir / "dumped.exr"), 1e-3f)
        << "the dumped scene renders what the scene renders";
}

}  // namespace
