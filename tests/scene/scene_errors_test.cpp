// Malformed scenes: each must fail with the file, the JSON pointer (or line:col) and a phrase
// saying what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/scene_json.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

struct BadScene {
    const char* name;
    std::string json;
    std::vector<std::string> sets;
    std::string
        where;  // expected right after the file name (or, for an override, alone), then ": "
    std::string phrase;  // expected anywhere in the message
};

std::string v1(const std::string& body) {
    return "{\"version\": 1" + (body.empty() ? "" : ", " + body) + "}";
}
std::string model(const std::string& body) {
    return v1(R"("models": [{"builtin": "sphere-grid", )" + body + "}]");
}
std::string material(const std::string& body) {
    return model(R"("materials": {"Red": {)" + body + "}}");
}

const std::vector<BadScene> kBadScenes = {
    // Syntax: line:column from nlohmann's byte offset.
    {"truncated", "{\n  \"version\": 1,\n  \"models\": [}\n", {}, ":3:14", "unexpected '}'"},
    {"trailing_comma", "{\"version\": 1,}", {}, ":1:15", "expected string literal"},
    {"bare_word", "{\n\"version\": one}", {}, ":2:12", "invalid literal"},
    {"root_not_object", "[1, 2]", {}, ":/", "expected an object, got array"},
    // Top level.
    {"missing_version", R"({"models": []})", {}, ":/", "missing required key 'version'"},
    {"version_2", R"({"version": 2})", {}, ":/version", "unsupported scene format version 2"},
    {"version_string", R"({"version": "1"})", {}, ":/version", "expected an integer, got string"},
    {"top_typo", v1(R"("modles": [])"), {}, ":/modles", "did you mean 'models'?"},
    {"models_object", v1(R"("models": {})"), {}, ":/models", "expected an array of models"},
    {"ambient_negative", v1(R"("ambient": -1)"), {}, ":/ambient", "must be >= 0"},
    {"ambient_word",
     v1(R"("ambient": "some")"),
     {},
     ":/ambient",
     "expected a number >= 0 or \"auto\", got \"some\""},
    {"output_jpg", v1(R"("output": "out.jpg")"), {}, ":/output", "unsupported extension"},
    // 16384² × 256 importance samples: 64 Gi samples, hours per frame on lavapipe.
    {"shaded_samples_ceiling",
     v1(R"("render": {"width": 16384, "height": 16384, "ibl": "importance", "samples": 256})"),
     {},
     ":/render/samples",
     "64 Gi shaded samples per frame"},
    // Models.
    {"model_without_source",
     v1(R"("models": [{"visible": true}])"),
     {},
     ":/models/0",
     "missing 'path' (a glTF file) or 'builtin'"},
    {"model_both_sources", model(R"("path": "a.gltf")"), {}, ":/models/0", "not both"},
    {"builtin_typo",
     v1(R"("models": [{"builtin": "spheres"}])"),
     {},
     ":/models/0/builtin",
     "did you mean 'sphere'?"},
    {"gltf_missing",
     v1(R"("models": [{"path": "nope/Missing.gltf"}])"),
     {},
     ":/models/0/path",
     "file 'nope/Missing.gltf' not found; looked in:"},
    {"transform_typo",
     model(R"("transform": {"translate": [0, 0, 0]})"),
     {},
     ":/models/0/transform/translate",
     "did you mean 'translation'?"},
    {"rotation_short",
     model(R"("transform": {"rotation": [1, 2]})"),
     {},
     ":/models/0/transform/rotation",
     "expected an array of 3 numbers, got 2 elements"},
    {"quat_zero",
     model(R"("transform": {"rotation": {"quat": [0, 0, 0, 0]}})"),
     {},
     ":/models/0/transform/rotation/quat",
     "zero length"},
    {"scale_zero",
     model(R"("transform": {"scale": [1, 0, 1]})"),
     {},
     ":/models/0/transform/scale",
     "must not be zero"},
    {"matrix_15",
     model(R"("transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]})"),
     {},
     ":/models/0/transform/matrix",
     "16 numbers"},
    {"matrix_and_trs",
     model(R"("transform": {"translation": [1,2,3], "matrix": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})"),
     {},
     ":/models/0/transform/matrix",
     "replaces translation/rotation/scale"},
    {"visible_number",
     model(R"("visible": 1)"),
     {},
     ":/models/0/visible",
     "expected true or false, got number"},
    {"scene_negative",
     model(R"("scene": -1)"),
     {},
     ":/models/0/scene",
     "expected a glTF scene index (an integer >= 0) or name (a non-empty string), got -1"},
    {"scene_empty_name", model(R"("scene": "")"), {}, ":/models/0/scene", "got an empty string"},
    {"scene_fraction", model(R"("scene": 1.5)"), {}, ":/models/0/scene", "got 1.5"},
    {"scene_on_builtin",
     model(R"("scene": 0)"),
     {},
     ":/models/0/scene",
     "built-in models have none"},
    {"variant_empty", model(R"("variant": "")"), {}, ":/models/0/variant", "got an empty string"},
    {"variant_on_builtin",
     model(R"("variant": "Yellow")"),
     {},
     ":/models/0/variant",
     "built-in models have none"},
    {"ior_below_one", material(R"("ior": 0.5)"), {}, ":/models/0/materials/Red/ior", "must be"},
    {"clearcoat_high",
     material(R"("clearcoat": 2)"),
     {},
     ":/models/0/materials/Red/clearcoat",
     "must be in [0, 1]"},
    {"sheen_colour_short",
     material(R"("sheenColor": [1, 1])"),
     {},
     ":/models/0/materials/Red/sheenColor",
     ""},
    {"iridescence_high",
     material(R"("iridescence": 1.5)"),
     {},
     ":/models/0/materials/Red/iridescence",
     "must be in [0, 1]"},
    {"iridescence_ior_low",
     material(R"("iridescenceIor": 0.8)"),
     {},
     ":/models/0/materials/Red/iridescenceIor",
     "must be"},
    {"iridescence_thickness_one",
     material(R"("iridescenceThickness": [400])"),
     {},
     ":/models/0/materials/Red/iridescenceThickness",
     ""},
    {"iridescence_thickness_negative",
     material(R"("iridescenceThickness": [100, -1])"),
     {},
     ":/models/0/materials/Red/iridescenceThickness/1",
     "must be >= 0"},
    // Material overrides.
    {"roughness_high",
     material(R"("roughness": 1.5)"),
     {},
     ":/models/0/materials/Red/roughness",
     "must be in [0, 1]"},
    {"roughness_typo",
     material(R"("rougness": 0.5)"),
     {},
     ":/models/0/materials/Red/rougness",
     "did you mean 'roughness'?"},
    {"metallic_string",
     model(R"("materials": [{"index": 0}, {"index": 1}, {"index": 2, "metallic": "high"}])"),
     {},
     ":/models/0/materials/2/metallic",
     "expected a number, got string"},
    {"material_index_negative",
     model(R"("materials": [{"index": -1}])"),
     {},
     ":/models/0/materials/0/index",
     "out of range"},
    {"material_unaddressed",
     model(R"("materials": [{"roughness": 0.1}])"),
     {},
     ":/models/0/materials/0",
     "missing 'name' or 'index'"},
    {"alpha_mode",
     material(R"("alphaMode": "cutout")"),
     {},
     ":/models/0/materials/Red/alphaMode",
     "unknown alpha mode 'cutout'"},
    {"base_color_5",
     material(R"("baseColor": [1, 1, 1, 1, 1])"),
     {},
     ":/models/0/materials/Red/baseColor",
     "3 or 4 numbers"},
    {"texture_missing",
     material(R"("baseColorTexture": "missing.png")"),
     {},
     ":/models/0/materials/Red/baseColorTexture",
     "file 'missing.png' not found"},
    // Lights.
    {"light_type",
     v1(R"("lights": [{"type": "area"}])"),
     {},
     ":/lights/0/type",
     "unknown light type 'area'"},
    {"light_color_negative",
     v1(R"("lights": [{"color": [1, -1, 1]}])"),
     {},
     ":/lights/0/color/1",
     "must be >= 0"},
    {"light_r0_zero", v1(R"("lights": [{"r0": 0}])"), {}, ":/lights/0/r0", "must be > 0"},
    {"spot_cones",
     v1(R"("lights": [{"type": "spot", "innerCone": 40, "outerCone": 30}])"),
     {},
     ":/lights/0/innerCone",
     "must not exceed outerCone"},
    {"point_with_cone",
     v1(R"("lights": [{"type": "point", "outerCone": 30}])"),
     {},
     ":/lights/0/outerCone",
     "not used by point lights"},
    {"directional_zero",
     v1(R"("lights": [{"type": "directional", "direction": [0, 0, 0]}])"),
     {},
     ":/lights/0/direction",
     "zero length"},
    // Environment.
    {"env_type",
     v1(R"("environment": {"type": "hdr"})"),
     {},
     ":/environment/type",
     "allowed: 'studio', 'sky', 'uniform', 'panorama', 'cubemap'"},
    {"env_no_type",
     v1(R"("environment": {"intensity": 2})"),
     {},
     ":/environment",
     "missing required key 'type'"},
    {"panorama_no_file",
     v1(R"("environment": {"type": "panorama"})"),
     {},
     ":/environment",
     "missing required key 'file'"},
    {"panorama_missing",
     v1(R"("environment": {"type": "panorama", "file": "sky.hdr"})"),
     {},
     ":/environment/file",
     "file 'sky.hdr' not found"},
    {"cubemap_five",
     v1(R"("environment": {"type": "cubemap", "faces": ["a","b","c","d","e"]})"),
     {},
     ":/environment/faces",
     "6 image paths"},
    {"cubemap_incomplete",
     v1(R"("environment": {"type": "cubemap", "faces": "incomplete"})"),
     {},
     ":/environment/faces",
     "missing: 'nx'"},
    {"uniform_with_file",
     v1(R"("environment": {"type": "uniform", "file": "x.hdr"})"),
     {},
     ":/environment/file",
     "not used by uniform environments"},
    // Camera.
    {"fov_180", v1(R"("camera": {"fov": 180})"), {}, ":/camera/fov", "must be in (0, 180)"},
    {"fov_zero",
     v1(R"("camera": {"position": [0, 0, 5], "fov": 0})"),
     {},
     ":/camera/fov",
     "must be in (0, 180)"},
    {"camera_typo", v1(R"("camera": {"fovy": 30})"), {}, ":/camera/fovy", "did you mean 'fov'?"},
    {"camera_coincide",
     v1(R"("camera": {"position": [1, 1, 1], "target": [1, 1, 1]})"),
     {},
     ":/camera",
     "position and target coincide"},
    {"camera_far_near",
     v1(R"("camera": {"near": 10, "far": 1})"),
     {},
     ":/camera/far",
     "far must be greater than near"},
    {"camera_gltf_builtin",
     v1(R"("models": [{"builtin": "sphere"}], "camera": {"gltf": 0})"),
     {},
     ":/camera",
     "builtin 'sphere', which has no cameras"},
    {"camera_gltf_model_range",
     v1(R"("models": [{"builtin": "sphere"}], "camera": {"gltf": "Cam", "model": 3})"),
     {},
     ":/camera/model",
     "out of range"},
    // Render settings.
    {"width_zero", v1(R"("render": {"width": 0})"), {}, ":/render/width", "out of range"},
    {"width_huge", v1(R"("render": {"width": 20000})"), {}, ":/render/width", "[1, 16384]"},
    {"height_fraction",
     v1(R"("render": {"height": 512.5})"),
     {},
     ":/render/height",
     "expected an integer"},
    {"msaa_3", v1(R"("render": {"msaa": 3})"), {}, ":/render/msaa", "must be 1, 2, 4 or 8"},
    {"samples_zero", v1(R"("render": {"samples": 0})"), {}, ":/render/samples", "[1, 65536]"},
    {"samples_huge", v1(R"("render": {"samples": 70000})"), {}, ":/render/samples", "[1, 65536]"},
    {"ibl_typo",
     v1(R"("render": {"ibl": "split_sum"})"),
     {},
     ":/render/ibl",
     "did you mean 'split-sum'?"},
    {"tonemap_unknown",
     v1(R"("render": {"tonemap": "filmic"})"),
     {},
     ":/render/tonemap",
     "allowed: 'none', 'reinhard', 'aces', 'neutral'"},
    {"view_typo",
     v1(R"("render": {"view": "normals"})"),
     {},
     ":/render/view",
     "did you mean 'normal'?"},
    {"background_name",
     v1(R"("render": {"background": "black"})"),
     {},
     ":/render/background",
     "unknown background 'black'"},
    {"background_short",
     v1(R"("render": {"background": [1, 0]})"),
     {},
     ":/render/background",
     "3 or 4 numbers"},
    {"render_typo",
     v1(R"("render": {"sample": 4})"),
     {},
     ":/render/sample",
     "did you mean 'samples'?"},
    // --set.
    {"set_index_range",
     v1(R"("lights": [{}])"),
     {"lights[3].intensity=2"},
     "--set 1 'lights[3].intensity=2'",
     "index 3 out of range: 'lights' has 1 element(s)"},
    {"set_empty_key", v1(""), {"camera..fov=1"}, "--set 1 'camera..fov=1'", "empty key"},
    {"set_no_equals", v1(""), {"camera.fov"}, "--set 1 'camera.fov'", "expected PATH=VALUE"},
    {"set_into_number",
     v1(R"("ambient": 0.1)"),
     {"ambient.x=1"},
     "--set 1 'ambient.x=1'",
     "'ambient' is number, not an object"},
    {"set_bad_index",
     v1(R"("lights": [])"),
     {"lights[x]=1"},
     "--set 1 'lights[x]=1'",
     "is not an index"},
    {"set_validated",
     v1(""),
     {"render.msaa=3"},
     "--set 1 'render.msaa=3': /render/msaa",
     "must be 1, 2, 4 or 8"},
    {"set_string_value",
     v1(""),
     {"render.tonemap=filmic"},
     "--set 1 'render.tonemap=filmic': /render/tonemap",
     "unknown tone mapper 'filmic'"},
};

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, ReportsPointerAndReason) {
    const BadScene& c = GetParam();
    test::TempDir dir;
    test::writeFile(dir.path / "incomplete" / "px.png", "not really an image");
    const fs::path file = test::writeFile(dir.path / (std::string(c.name) + ".json"), c.json);
    SceneLoadOptions options;
    options.sets = c.sets;
    const std::string msg = test::sceneErrorOf([&] { loadSceneFile(file, options); });
    const bool fromOverride = c.where.rfind("--", 0) == 0;  // located by the --set, not the file
    EXPECT_THAT(msg, HasSubstr((fromOverride ? "" : file.string()) + c.where + ": ")) << c.json;
    EXPECT_THAT(msg, HasSubstr(c.phrase)) << c.json;
}

std::string badSceneName(const ::testing::TestParamInfo<BadScene>& p) { return p.param.name; }
INSTANTIATE_TEST_SUITE_P(Scenes, BadSceneTest, ::testing::ValuesIn(kBadScenes), badSceneName);

TEST(SceneErrors, TableIsLargeEnough) { EXPECT_GE(kBadScenes.size(), 30u); }

TEST(SceneErrors, MissingSceneFile) {
    const std::string msg =
        test::sceneErrorOf([] { loadSceneFile("/nonexistent/dir/scene.json", {}); });
    EXPECT_THAT(msg, HasSubstr("/nonexistent/dir/scene.json: cannot read scene file"));
}

TEST(SceneErrors, ReportsEveryProblemInOnePass) {
    test::TempDir dir;
    const fs::path file = test::writeFile(dir.path / "many.json", R"({
        "version": 1,
        "models": [{"builtin": "sphere", "materials": {"M": {"roughness": 2}}}],
        "lights": [{"type": "laser"}],
        "camera": {"fov": 200},
        "render": {"msaa": 5, "widht": 100}
    })");
    try {
        loadSceneFile(file, {});
        FAIL() << "expected a SceneError";
    } catch (const SceneError& e) {
        ASSERT_EQ(e.problems().size(), 5u) << e.what();
        const std::string msg = e.what();
        for (const char* ptr : {"/models/0/materials/M/roughness", "/lights/0/type", "/camera/fov",
                                "/render/msaa", "/render/widht"})
            EXPECT_THAT(msg, HasSubstr(file.string() + ":" + ptr + ": "));
        EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 4) << "one problem per line";
        EXPECT_FALSE(e.onlyMissingFiles());
    }
}

TEST(SceneErrors, SceneErrorIsAnInputError) {
    EXPECT_THROW(parseScene(nlohmann::json::parse(R"({"version": 3})"), "x.json", {}), InputError);
}

TEST(SceneErrors, MissingFilesAreMarked) {
    try {
        parseScene(nlohmann::json::parse(R"({"version": 1, "models": [{"path": "no.gltf"}]})"),
                   "/tmp/x.json", {});
        FAIL() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_TRUE(e.onlyMissingFiles());
    }
}

}  // namespace
}  // namespace pbr
