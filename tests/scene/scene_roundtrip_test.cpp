// sceneToJson ↔ parseScene, defaults, --set, transforms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene_json.h"
#include "scene_compare.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A scene that uses every feature, with its referenced files created in `dir`.
json richScene(const fs::path& dir) {
    for (const char* f : {"model.gltf", "tex/albedo.png", "tex/normal.png", "sky.hdr"})
        test::writeFile(dir / f, "x");
    for (const char* f : {"posx", "negx", "posy", "negy", "posz", "negz"})
        test::writeFile(dir / "cube" / (std::string(f) + ".jpg"), "x");
    return json::parse(R"({
        "version": 1,
        "description": "every feature",
        "models": [
            {"path": "model.gltf", "scene": "Main",
             "transform": {"translation": [1, 2, 3], "rotation": [10, 20, 30], "scale": 2},
             "materials": {"Helmet": {"roughness": 0.25, "metallic": 1, "baseColor": [1, 0.5, 0.25],
                                      "emissive": [1, 1, 0], "emissiveStrength": 4,
                                      "normalScale": -1, "occlusionStrength": 0.5,
                                      "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true,
                                      "baseColorTexture": "tex/albedo.png",
                                      "normalTexture": "tex/normal.png"}}},
            {"builtin": "sphere", "visible": false,
             "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1]},
             "materials": [{"index": 0, "roughness": 0.9}, {"name": "x", "metallic": 0, "iridescence": 1,
                                                              "iridescenceIor": 1.8, "iridescenceThickness": [200, 600]}]},
            {"builtin": "sphere-grid", "transform": {"rotation": {"quat": [0, 0.7071068, 0, 0.7071068]},
                                                     "scale": [1, -1, 1]}}
        ],
        "lights": [
            {"type": "point", "position": [1, 2, 3], "color": [1, 0.8, 0.6], "intensity": 3, "r0": 2},
            {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "innerCone": 10,
             "outerCone": 25, "enabled": false},
            {"type": "directional", "direction": [1, -1, 0], "intensity": 0.5}
        ],
        "gltfLights": false,
        "environment": {"type": "cubemap", "faces": "cube", "rotation": 90, "intensity": 0.75},
        "ambient": 0.1,
        "camera": {"position": [0, 1, 8], "target": [0, 1, 0], "up": [0, 1, 0], "fov": 35,
                   "near": 0.1, "far": 100},
        "render": {"width": 640, "height": 360, "msaa": 8, "ibl": "split-sum", "samples": 64,
                   "iblDiffuse": false, "exposure": -1.5, "tonemap": "aces", "view": "roughness",
                   "background": [0.1, 0.2, 0.3, 0.5]},
        "output": ["out/render.exr", "out/render.png"]
    })");
}

TEST(SceneRoundTrip, RichSceneSurvivesDumpAndParse) {
    test::TempDir dir;
    const fs::path file = dir.path / "rich.json";
    const Scene first = parseScene(richScene(dir.path), file, {});
    const json dumped = sceneToJson(first);
    const Scene second = parseScene(dumped, file, {});
    test::expectSameScene(first, second);
    EXPECT_EQ(sceneToJson(second), dumped);

    // Spot checks that the values are the ones written, resolved.
    EXPECT_EQ(first.models[0].path, dir.path / "model.gltf");
    EXPECT_EQ(first.models[0].gltfSceneName, "Main");
    EXPECT_EQ(dumped["models"][0]["scene"], "Main");
    EXPECT_EQ(first.models[0].materials[0].alphaMode, AlphaMode::Mask);
    EXPECT_EQ(first.models[0].materials[0].baseColorFactor, glm::vec4(1, 0.5f, 0.25f, 1));
    EXPECT_EQ(first.models[0].transform.scale, glm::vec3(2.0f));
    EXPECT_EQ(first.models[1].materials[0].index, 0);
    EXPECT_EQ(first.models[1].materials[1].name, "x");
    const MaterialOverride& film = second.models[1].materials[1];  // after the dump and back
    EXPECT_EQ(film.iridescenceFactor, 1.0f);
    EXPECT_EQ(film.iridescenceIor, 1.8f);
    EXPECT_EQ(film.iridescenceThickness, glm::vec2(200.0f, 600.0f));
    EXPECT_EQ(first.models[2].transform.scale, glm::vec3(1, -1, 1));
    ASSERT_EQ(first.environment.faces.size(), 6u);
    EXPECT_EQ(first.environment.faces[1], dir.path / "cube" / "negx.jpg");
    EXPECT_EQ(first.render.background, BackgroundKind::Color);
    EXPECT_EQ(first.render.toneMapper, ToneMapper::Aces);
    EXPECT_EQ(first.outputs[0], dir.path / "out" / "render.exr");
    EXPECT_FALSE(first.render.useGltfLights);
    EXPECT_EQ(first.camera.mode, CameraMode::LookAt);
}

TEST(SceneRoundTrip, DefaultSceneSurvivesDumpAndParse) {
    const Scene def = defaultScene();
    const Scene back = parseScene(sceneToJson(def), {}, {});
    test::expectSameScene(def, back);
}

// "auto" (the default) is 0 with image-based diffuse light, the thesis's 0.04 without; a number
// is used in every mode.
TEST(SceneRoundTrip, AmbientIsAutomaticUnlessGiven) {
    const Scene automatic = parseScene(json::parse(R"({"version": 1, "ambient": "auto"})"), {}, {});
    EXPECT_FALSE(automatic.render.ambient.has_value());
    EXPECT_EQ(effectiveAmbient(automatic.render), 0.0f);
    RenderSettings noDiffuse = automatic.render;
    noDiffuse.iblDiffuse = false;
    EXPECT_EQ(effectiveAmbient(noDiffuse), 0.04f);
    RenderSettings noIbl = automatic.render;
    noIbl.ibl = IblMode::Off;
    EXPECT_EQ(effectiveAmbient(noIbl), 0.04f);
    const Scene given = parseScene(json::parse(R"({"version": 1, "ambient": 0.1})"), {}, {});
    EXPECT_EQ(effectiveAmbient(given.render), 0.1f);
    EXPECT_EQ(sceneToJson(given)["ambient"].dump(), "0.1") << "floats are written in their shortest form";
}

TEST(SceneRoundTrip, DefaultsAreFilledIn) {
    const Scene s = parseScene(json::parse(R"({"version": 1})"), {}, {});
    const json j = sceneToJson(s);
    EXPECT_EQ(j["render"]["width"], 512);
    EXPECT_EQ(j["render"]["height"], 512);
    // MSAA, samples and the shading terms come from the quality preset (tests/scene/quality_preset_test.cpp).
    EXPECT_EQ(j["render"]["quality"], "default");
    EXPECT_FALSE(j["render"].contains("msaa"));
    EXPECT_EQ(j["render"]["ibl"], "importance");
    EXPECT_EQ(j["render"]["tonemap"], "neutral");
    EXPECT_EQ(j["render"]["view"], "final");
    EXPECT_EQ(j["render"]["background"], "environment");
    EXPECT_EQ(j["ambient"], "auto");
    EXPECT_EQ(j["gltfLights"], true);
    EXPECT_EQ(j["environment"]["type"], "studio");
    EXPECT_EQ(j["camera"]["fov"], 45.0);
    EXPECT_FALSE(j["camera"].contains("position")) << "automatic framing has no position";
    EXPECT_TRUE(j["models"].empty());
    EXPECT_TRUE(j["output"].empty());
}

TEST(SceneSet, ExamplesFromTheBrief) {
    json doc = json::parse(R"({"version": 1, "models": [{"builtin": "sphere"}],
                               "lights": [{"type": "point"}]})");
    applySetOverride(doc, "camera.fov=30");
    applySetOverride(doc, "lights[0].color=[1,0.8,0.6]");
    applySetOverride(doc, "models[0].materials.Helmet.roughness=0.2");
    EXPECT_EQ(doc["camera"]["fov"], 30);
    EXPECT_EQ(doc["lights"][0]["color"], json::parse("[1,0.8,0.6]"));
    EXPECT_EQ(doc["models"][0]["materials"]["Helmet"]["roughness"], 0.2);
    const Scene s = parseScene(doc, {}, {});
    EXPECT_EQ(s.camera.fovDeg, 30.0f);
    EXPECT_EQ(s.lights[0].color, glm::vec3(1, 0.8f, 0.6f));
    ASSERT_EQ(s.models[0].materials.size(), 1u);
    EXPECT_EQ(s.models[0].materials[0].name, "Helmet");
    EXPECT_EQ(s.models[0].materials[0].roughnessFactor, 0.2f);
}

TEST(SceneSet, ValuesThatAreNotJsonAreStrings) {
    json doc = json::object();
    applySetOverride(doc, "render.tonemap=aces");
    applySetOverride(doc, "output=out/a b.png");
    applySetOverride(doc, "render.iblDiffuse=false");
    EXPECT_EQ(doc["render"]["tonemap"], "aces");
    EXPECT_EQ(doc["output"], "out/a b.png");
    EXPECT_EQ(doc["render"]["iblDiffuse"], false);
}

TEST(SceneSet, AppendRemoveAndQuotedKeys) {
    json doc = json::parse(R"({"lights": [{"type": "point"}, {"type": "spot"}], "ambient": 0.5})");
    applySetOverride(doc, R"(lights[+]={"type": "directional"})");
    applySetOverride(doc, "lights[0]=null");
    applySetOverride(doc, "ambient=null");
    applySetOverride(doc, R"(models[+].materials["Material.001"].metallic=1)");
    ASSERT_EQ(doc["lights"].size(), 2u);
    EXPECT_EQ(doc["lights"][0]["type"], "spot");
    EXPECT_EQ(doc["lights"][1]["type"], "directional");
    EXPECT_FALSE(doc.contains("ambient"));
    EXPECT_EQ(doc["models"][0]["materials"]["Material.001"]["metallic"], 1);
}

TEST(SceneSet, AppliesToTheDefaultScene) {
    SceneLoadOptions options;
    options.sets = {"render.width=256", "lights[0].intensity=3", "models[0].builtin=sphere",
                    "environment.type=sky"};
    const Scene s = applySetsToScene(defaultScene(), options);
    EXPECT_EQ(s.render.width, 256);
    EXPECT_EQ(s.lights[0].intensity, 3.0f);
    EXPECT_EQ(s.models[0].builtin, "sphere");
    EXPECT_EQ(s.environment.kind, EnvironmentKind::Sky);
    EXPECT_EQ(s.lights[0].position, defaultScene().lights[0].position);

    options.sets = {"render.msaa=16"};
    const std::string msg = test::sceneErrorOf([&] { applySetsToScene(defaultScene(), options); });
    EXPECT_THAT(msg,
                HasSubstr("--set 1 'render.msaa=16': /render/msaa: msaa must be 1, 2, 4 or 8"));
}

TEST(SceneSet, AppliedBeforeValidationWhenLoading) {
    test::TempDir dir;
    const fs::path file = test::writeFile(dir.path / "s.json", R"({"version": 1, "render": {"msaa": 3}})");
    SceneLoadOptions options;
    options.sets = {"render.msaa=2", "render.samples=128"};
    const Scene s = loadSceneFile(file, options);  // the bad msaa is overridden first
    EXPECT_EQ(s.render.msaa, 2);
    EXPECT_EQ(s.render.iblSamples, 128);
}

TEST(SceneTransform, EulerIsXThenYThenZAboutWorldAxes) {
    const Scene s = parseScene(json::parse(R"({"version": 1, "models": [
        {"builtin": "sphere", "transform": {"rotation": [90, 90, 0]}},
        {"builtin": "sphere", "transform": {"rotation": [0, 90, 0]}}]})"), {}, {});
    // Rx(90) takes +Y to +Z, then Ry(90) takes +Z to +X.
    const glm::vec3 y = s.models[0].transform.rotation * glm::vec3(0, 1, 0);
    EXPECT_NEAR(y.x, 1.0f, 1e-6f);
    EXPECT_NEAR(y.y, 0.0f, 1e-6f);
    EXPECT_NEAR(y.z, 0.0f, 1e-6f);
    const glm::vec3 x = s.models[1].transform.rotation * glm::vec3(1, 0, 0);
    EXPECT_NEAR(x.z, -1.0f, 1e-6f);  // right-handed: +90° about +Y takes +X to -Z
}

TEST(SceneTransform, MatrixIsColumnMajorAndQuatIsXyzw) {
    const Scene s = parseScene(json::parse(R"({"version": 1, "models": [
        {"builtin": "sphere", "transform": {"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 7,8,9,1]}},
        {"builtin": "sphere", "transform": {"rotation": {"quat": [0, 0, 1, 1]}, "translation": [1, 0, 0]}}]})"),
                               {}, {});
    const glm::vec4 p = s.models[0].transform.toMatrix() * glm::vec4(1, 1, 1, 1);
    EXPECT_EQ(p, glm::vec4(9, 10, 11, 1));
    const glm::quat q = s.models[1].transform.rotation;  // normalised 90° about +Z
    EXPECT_NEAR(q.z, 0.7071068f, 1e-6f);
    EXPECT_NEAR(q.w, 0.7071068f, 1e-6f);
    const glm::vec4 moved = s.models[1].transform.toMatrix() * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(moved.x, 1.0f, 1e-6f);
    EXPECT_NEAR(moved.y, 1.0f, 1e-6f);
}

TEST(SceneCamera, ModesFollowTheKeysGiven) {
    const auto camera = [](const char* text) {
        return parseScene(json::parse(std::string(R"({"version": 1, "models": [{"builtin": "sphere"}, )") +
                                      R"({"path": ")" + PBR_SOURCE_DIR + R"(/tests/data/meshopt/suzanne-meshopt.gltf"}], "camera": )" +
                                      text + "}"),
                          {}, {})
            .camera;
    };
    EXPECT_EQ(camera(R"({"fov": 20})").mode, CameraMode::Auto);
    EXPECT_EQ(camera(R"({"fov": 20})").fovDeg, 20.0f);
    EXPECT_EQ(camera(R"({"position": [0, 0, 3]})").mode, CameraMode::LookAt);
    const CameraDesc g = camera(R"({"gltf": "Main", "model": 1})");
    EXPECT_EQ(g.mode, CameraMode::Gltf);
    EXPECT_EQ(g.gltfName, "Main");
    EXPECT_EQ(g.model, 1);
    EXPECT_EQ(camera(R"({"gltf": 2, "model": 1})").gltfIndex, 2);
}

}  // namespace
}  // namespace pbr
