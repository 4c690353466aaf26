// The bad-input matrix (issue 13): hostile or broken scenes, models and files, each through the
// executable. Every case must exit 2 with a message naming the file and the element, write no
// output, and finish (each run is under `timeout`, so a hang fails instead of blocking the suite).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <limits>

#include "cli/gltf_text.h"
#include "cli/run_pbrender.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct BadInput {
    const char* name;
    // Writes what the case needs into `dir`; returns the arguments after `pbrender`.
    std::function<std::string(const fs::path& dir)> setup;
    std::vector<std::string> expected;  // parts of the message
};

// A scene rendering model `m.gltf` (or .glb) of the case folder to a.png.
std::string renderModel(const fs::path& dir, const std::string& model) {
    writeText(dir / "scene.json",
              R"({"version": 1, "render": {"width": 32, "height": 32, "msaa": 1},
        "models": [{"path": ")" +
                  model + "\"}]}");
    return "render " + shellQuoted(dir / "scene.json") + " -o " + shellQuoted(dir / "a.png");
}

std::string renderGltf(const fs::path& dir, const json& gltf) {
    writeText(dir / "m.gltf", gltf.dump());
    return renderModel(dir, "m.gltf");
}

// A triangle whose buffer holds `bytes` after the triangle's own 44 bytes, at offset 44.
json withExtraBytes(const std::string& bytes) {
    json g = triangleGltf();
    const std::string all = triangleBytes() + bytes;
    g["buffers"][0] = {{"byteLength", all.size()}, {"uri", dataUri(all)}};
    g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", bytes.size()}});
    return g;
}

std::string glb(const std::string& jsonText, uint32_t declaredLength, uint32_t chunkLength) {
    std::string out = "glTF";
    auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(declaredLength);
    u32(chunkLength);
    out += "JSON";
    return out + jsonText;
}

std::string scene(const fs::path& dir, const std::string& body) {
    writeText(dir / "scene.json",
              "{\"version\": 1, \"render\": {\"width\": 32, \"height\": 32}" + body + "}");
    return "render " + shellQuoted(dir / "scene.json") + " -o " + shellQuoted(dir / "a.png");
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

const std::vector<BadInput> kCases = {
    // Files that are not regular files: named as such, never opened (a FIFO would block).
    {"SceneIsADirectory",
     [](const fs::path& d) {
         fs::create_directory(d / "s.json");
         return "validate " + shellQuoted(d / "s.json");
     },
     {"s.json", "is a directory"}},
    {"SceneIsAFifo",
     [](const fs::path& d) {
         mkfifo((d / "s.json").c_str(), 0600);
         return "render " + shellQuoted(d / "s.json") + " -o " + shellQuoted(d / "a.png");
     },
     {"s.json", "is not a regular file (a FIFO)"}},
    {"ValidateFifo",
     [](const fs::path& d) {
         mkfifo((d / "s.json").c_str(), 0600);
         return "validate " + shellQuoted(d / "s.json");
     },
     {"s.json", "is not a regular file (a FIFO)"}},
    {"SceneIsDevZero",
     [](const fs::path& d) { return "render /dev/zero -o " + shellQuoted(d / "a.png"); },
     {"/dev/zero", "is not a regular file (a character device)"}},
    {"SceneIsDevUrandom",
     [](const fs::path&) { return std::string("validate /dev/urandom"); },
     {"/dev/urandom", "is not a regular file"}},
    {"ModelIsADirectory",
     [](const fs::path& d) {
         fs::create_directory(d / "m.gltf");
         return renderModel(d, "m.gltf");
     },
     {"scene.json:/models/0/path", "m.gltf is a directory; expected a file"}},
    {"ModelIsAFifo",
     [](const fs::path& d) {
         mkfifo((d / "m.gltf").c_str(), 0600);
         return renderModel(d, "m.gltf");
     },
     {"scene.json:/models/0/path", "is not a regular file (a FIFO)"}},
    {"ToleranceIsDevZero",
     [](const fs::path& d) {
         writeText(d / "b.png", "x");
         return "compare " + shellQuoted(d / "b.png") + " " + shellQuoted(d / "b.png") + " --tolerance /dev/zero";
     },
     {"/dev/zero", "is not a regular file"}},
    {"ToleranceIsAFifo",
     [](const fs::path& d) {
         mkfifo((d / "t.json").c_str(), 0600);
         return "compare " + shellQuoted(d / "x.png") + " " + shellQuoted(d / "y.png") + " --tolerance " +
                shellQuoted(d / "t.json");
     },
     {"t.json", "is not a regular file (a FIFO)"}},
    // Numbers.
    {"SceneNumberOverflow",
     [](const fs::path& d) { return scene(d, ", \"ambient\": 1e999"); },
     {"scene.json:/ambient", "does not fit a double"}},
    {"SetNumberOverflow",
     [](const fs::path& d) { return scene(d, "") + " --set camera.fov=1e999"; },
     {"--set 1 'camera.fov=1e999'", "does not fit a double"}},
    {"SetHugeIndex",
     [](const fs::path& d) { return scene(d, "") + " --set 'lights[99999999999999999999]=1'"; },
     {"--set 1", "index [99999999999999999999] is too large"}},
    {"ExposureNaN",
     [](const fs::path& d) { return scene(d, "") + " --exposure nan"; },
     {"--exposure: /render/exposure: not a finite number"}},
    {"ExposureInf",
     [](const fs::path& d) { return scene(d, "") + " --exposure inf"; },
     {"--exposure: /render/exposure: not a finite number"}},
    {"ExposureHuge",
     [](const fs::path& d) { return scene(d, "") + " --exposure 1e300"; },
     {"--exposure: /render/exposure: not a finite number"}},
    {"SingularSceneMatrix",
     [](const fs::path& d) {
         return scene(
             d,
             R"(, "models": [{"builtin": "sphere", "transform": {"matrix": [0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,1]}}])");
     },
     {"scene.json:/models/0/transform/matrix", "singular"}},
    // Duplicates.
    {"DuplicateSceneKey",
     [](const fs::path& d) { return scene(d, ", \"render\": {\"width\": 8}"); },
     {"scene.json:/render", "duplicate key 'render'"}},
    {"DuplicateNestedKey",
     [](const fs::path& d) {
         writeText(d / "scene.json", R"({"version": 1, "camera": {"fov": 30, "fov": 60}})");
         return "validate " + shellQuoted(d / "scene.json");
     },
     {"scene.json:/camera/fov", "duplicate key 'fov'"}},
    {"DuplicateToleranceKey",
     [](const fs::path& d) {
         writeText(d / "t.json", R"({"threshold": 0.1, "threshold": 0.5})");
         return "compare " + shellQuoted(d / "x.png") + " " + shellQuoted(d / "y.png") + " --tolerance " +
                shellQuoted(d / "t.json");
     },
     {"t.json:/threshold", "duplicate key 'threshold'"}},
    {"DuplicateAov",
     [](const fs::path& d) { return scene(d, "") + " --aov depth,normal,depth"; },
     {"--aov depth,normal,depth", "'depth' is listed twice"}},
    // glTF: container and document.
    {"GlbTruncatedHeader",
     [](const fs::path& d) {
         writeText(d / "m.glb", "glTF\x02");
         return renderModel(d, "m.glb");
     },
     {"m.glb"}},
    {"GlbChunkBeyondFile",
     [](const fs::path& d) {
         writeText(d / "m.glb", glb(R"({"asset":{"version":"2.0"}})", 1000, 900));
         return renderModel(d, "m.glb");
     },
     {"m.glb"}},
    {"GlbBadChunkType",
     [](const fs::path& d) {
         std::string bytes = glb(R"({"asset":{"version":"2.0"}}  )", 48, 28);
         bytes.replace(16, 4, "JSOX");
         writeText(d / "m.glb", bytes);
         return renderModel(d, "m.glb");
     },
     {"m.glb"}},
    {"JsonThatIsNotGltf",
     [](const fs::path& d) {
         return renderGltf(d, json{{"version", 1}});
     },
     {"m.gltf", "not a glTF 2.0 file"}},
    {"AssetVersion1",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["asset"]["version"] = "1.0";
         return renderGltf(d, g);
     },
     {"m.gltf", "asset.version is '1.0'"}},
    // glTF: data.
    {"IndexBeyondVertexCount",
     [](const fs::path& d) {
         json g = triangleGltf();
         const std::string bytes =
             floatBytes({0, 0, 0, 1, 0, 0, 0, 1, 0}) + uint16Bytes({0, 1, 7, 0});
         g["buffers"][0]["uri"] = dataUri(bytes);
         return renderGltf(d, g);
     },
     {"m.gltf", "meshes[0]", "index 7"}},
    {"BufferViewBeyondBuffer",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["bufferViews"][0]["byteLength"] = 4000;
         return renderGltf(d, g);
     },
     {"m.gltf", "bufferView"}},
    {"SparseIndexOutOfRange",
     [](const fs::path& d) {
         json g = withExtraBytes(uint16Bytes({9, 0}));
         g["accessors"][0]["sparse"] = {{"count", 1},
                                        {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                        {"values", {{"bufferView", 0}}}};
         return renderGltf(d, g);
     },
     {"m.gltf", "accessor 0 (POSITION)", "sparse index 9 >= count 3"}},
    {"NodeCycle",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["nodes"] = json::array({{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}});
         return renderGltf(d, g);
     },
     {"m.gltf", "node cycle"}},
    {"NodeIsItsOwnChild",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["nodes"][0]["children"] = {0};
         return renderGltf(d, g);
     },
     {"m.gltf", "nodes[0]"}},
    {"NaNPosition",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["buffers"][0]["uri"] = dataUri(triangleBytes({0, 0, 0, kNaN, 0, 0, 0, 1, 0}));
         g["accessors"][0].erase("min");
         g["accessors"][0].erase("max");
         return renderGltf(d, g);
     },
     {"m.gltf", "meshes[0] primitives[0]", "accessor 0 (POSITION): element 1 is not finite"}},
    {"InfNormal",
     [](const fs::path& d) {
         json g = withExtraBytes(floatBytes({0, 0, 1, 0, 0, 1, kInf, 0, 1}));
         g["accessors"].push_back(
             {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
         g["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
         return renderGltf(d, g);
     },
     {"m.gltf", "meshes[0] primitives[0]", "accessor 2 (NORMAL): element 2 is not finite"}},
    {"InfNodeTranslation",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["nodes"][0]["translation"] = {1e39, 0, 0};
         return renderGltf(d, g);
     },
     {"m.gltf", "nodes[0]", "translation[0]", "not a finite 32-bit float"}},
    {"CorruptDracoBuffer",
     [](const fs::path& d) {
         json g = withExtraBytes("DRACO\x02\x02\x01\x01\x00garbage-not-a-mesh.....");
         g["extensionsUsed"] = g["extensionsRequired"] = {"KHR_draco_mesh_compression"};
         g["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"] = {
             {"bufferView", 2}, {"attributes", {{"POSITION", 0}}}};
         return renderGltf(d, g);
     },
     {"m.gltf", "meshes[0] primitives[0]: KHR_draco_mesh_compression",
      "bufferView 2 is not a decodable Draco mesh"}},
    {"InstancingRotationOfTheWrongType",
     [](const fs::path& d) {
         json g = triangleGltf();  // accessor 0 is the triangle's 3 VEC3 positions
         g["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
         g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"] = {{"attributes", {{"ROTATION", 0}}}};
         return renderGltf(d, g);
     },
     {"m.gltf", "nodes[0]: EXT_mesh_gpu_instancing", "accessor 0 (ROTATION)", "VEC4"}},
    {"ZeroVertices",
     [](const fs::path& d) {
         json g = triangleGltf();
         g["accessors"][0]["count"] = 0;
         return renderGltf(d, g);
     },
     {"m.gltf", "accessor"}},
    // Render targets beyond the device's memory are refused before anything is allocated (this
    // was "vk::Image::bindMemory: ErrorOutOfDeviceMemory", exit 1).
    {"RenderTargetsBeyondDeviceMemory",
     [](const fs::path& d) { return "render --width 16384 --height 16384 -o " + shellQuoted(d / "a.png"); },
     {"render.width/height", "16384x16384 at 4x MSAA needs 32.0 GiB of render targets"}},
    // A scene's own outputs stay in its folder: `../` or an absolute path could overwrite any file.
    {"SceneOutputLeavesItsFolderWithDotDot",
     [](const fs::path& d) {
         fs::create_directory(d / "sub");
         writeText(d / "sub" / "s.json", R"({"version": 1, "output": "x/../../a.png"})");
         return "render " + shellQuoted(d / "sub" / "s.json");
     },
     {"s.json:/output", "is outside the scene's folder", "--allow-external-paths"}},
    {"SceneOutputIsAnAbsolutePathElsewhere",
     [](const fs::path& d) {
         fs::create_directory(d / "sub");
         writeText(d / "sub" / "s.json",
                   R"({"version": 1, "output": ["sub.png", ")" + (d / "a.png").string() + "\"]}");
         return "render " + shellQuoted(d / "sub" / "s.json");
     },
     {"s.json:/output/1", "is outside the scene's folder"}},
};

class BadInputMatrix : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputMatrix, ExitsTwoWithALocatedMessageAndNoOutput) {
    const BadInput& c = GetParam();
    const fs::path dir = freshTempDir(std::string("matrix_") + c.name);
    const std::string args = c.setup(dir);
    const RunResult r = runPbrender(args, "timeout 60");
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    for (const std::string& part : c.expected)
        EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r.err;
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "a.png"));
    fs::remove_all(dir);
}

std::string caseName(const ::testing::TestParamInfo<BadInput>& p) {
    return p.param.name;
}
INSTANTIATE_TEST_SUITE_P(Cases, BadInputMatrix, ::testing::ValuesIn(kCases), caseName);

}  // namespace
