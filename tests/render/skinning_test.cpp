// Skins and morph targets on the device against the CPU evaluation (assets/deform.h): a posed
// frame rendered with GPU deformation (pbr_deformed.vert, shadow_deformed.vert) equals the same
// frame rendered from vertices deformed on the CPU and drawn rigidly. And a frame sequence
// re-poses in place: the next frame's joint matrices reach the shader without a new upload.
#include <gtest/gtest.h>

#include "anim/frame_scene.h"
#include "assets/asset_root.h"
#include "assets/deform.h"
#include "compare/compare.h"
#include "render_test_util.h"

namespace pbr::test {
namespace {

// Automatic camera, studio light, a sun that casts shadows onto the model itself, 96².
Scene animatedScene(const std::filesystem::path& path, const std::string& clip) {
    Scene scene;
    scene.models.push_back(gltfModel(path));
    LightDesc sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.6f));
    sun.intensity = 2.0f;
    scene.lights.push_back(sun);
    scene.render.width = 96;
    scene.render.height = 96;
    scene.render.msaa = 1;
    scene.render.background = BackgroundKind::Transparent;
    scene.animation.present = true;
    GltfAnimationRef ref;
    ref.model = 0;
    if (clip != "all") ref.name = clip;
    scene.animation.gltf.push_back(ref);
    return scene;
}

LoadedScene loadFrame(const Scene& scene, int frame) {
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    const anim::FrameEvaluator frames(loaded);
    frames.apply(loaded, frame);
    return loaded;
}

// The frame with every deformed instance replaced by a rigid copy of its mesh whose vertices
// deformVertex moved: what the GPU must draw, computed on the CPU.
LoadedScene bakedOnCpu(const LoadedScene& posed) {
    LoadedScene baked = posed;
    baked.contentId = posed.contentId + (uint64_t(1) << 40);  // other geometry: a new upload
    for (size_t mi = 0; mi < baked.models.size(); ++mi) {
        Model& model = baked.models[mi].model;
        baked.scene.models[mi].path += ".cpu";  // its own device model (they are cached by path)
        for (MeshInstance& inst : model.instances) {
            if (!inst.deformed()) continue;
            Mesh mesh = model.meshes[size_t(inst.mesh)];
            for (Primitive& prim : mesh.primitives) {
                const Primitive source = prim;
                for (size_t v = 0; v < prim.vertices.size(); ++v) {
                    const DeformedVertex d = deformVertex(source, v, inst.joints, inst.weights);
                    prim.vertices[v].position = d.position;
                    prim.vertices[v].normal = d.normal;
                    prim.vertices[v].tangent = glm::vec4(d.tangent, prim.vertices[v].tangent.w);
                }
                prim.skin = {};
                prim.targets.clear();
            }
            model.meshes.push_back(std::move(mesh));
            inst.mesh = int(model.meshes.size() - 1);
            inst.skin = -1;
            inst.joints.clear();
            inst.weights.clear();  // posedBounds stay: the same framing and shadow fit
        }
    }
    return baked;
}

struct Difference {
    int pixels = 0;  // pixels where a channel differs by more than 0.01
    float max = 0.0f;
};

Difference difference(const Image& a, const Image& b) {
    Difference d;
    for (size_t i = 0; i < a.pixelCount(); ++i) {
        float m = 0.0f;
        for (int c = 0; c < 4; ++c)
            m = std::max(m, std::abs(a.pixels[i * 4 + c] - b.pixels[i * 4 + c]));
        d.pixels += m > 0.01f;
        d.max = std::max(d.max, m);
    }
    return d;
}

// Measured on lavapipe: 0 pixels differ by more than 0.01 for every model (max difference
// ~1e-5: the GPU and CPU round the joint blend differently). A bug gives hundreds: the GPU
// drawing the bind pose instead of CesiumMan's walk at frame 10 differs in 1000+ pixels.
void expectGpuMatchesCpu(const std::filesystem::path& path, const std::string& clip, int frame) {
    const LoadedScene posed = loadFrame(animatedScene(path, clip), frame);
    RenderStats stats;
    const Image gpu = sharedRenderer().render(posed, stats);
    const Image cpu = sharedRenderer().render(bakedOnCpu(posed), stats);
    const Difference d = difference(gpu, cpu);
    ::testing::Test::RecordProperty("differing_pixels", d.pixels);
    EXPECT_LE(d.pixels, 2) << path << " frame " << frame << ": max difference " << d.max;
    EXPECT_GT(coveredPixels(gpu), 96 * 96 / 50) << "an empty frame matching an empty frame";
}

// Each test is its own process under ctest (~1.3 s of device and environment set-up on
// lavapipe), so the models share two tests.
TEST(Skinning, GpuDeformationMatchesTheCpuEvaluation) {
    REQUIRE_ASSETS();
    const auto models = assetRoot() / "models";
    expectGpuMatchesCpu(models / "CesiumMan" / "glTF" / "CesiumMan.gltf", "all", 10);
    expectGpuMatchesCpu(models / "SimpleSkin" / "glTF" / "SimpleSkin.gltf", "all", 30);
    expectGpuMatchesCpu(models / "Fox" / "glTF" / "Fox.gltf", "Run", 5);
    expectGpuMatchesCpu(models / "AnimatedMorphCube" / "glTF-Quantized" / "AnimatedMorphCube.gltf",
                        "all", 75);
}

double flipMean(const Image& reference, const Image& candidate) {
    compare::Tolerance tolerance;
    tolerance.flipMean = 1.0;
    return compare::compareImages(compare::makeCompareInputs(reference, candidate, true), tolerance)
        .flipStats.mean;
}

// A frame sequence re-poses in place: the next frame's pose reaches the shader with the same
// upload, and the result equals a fresh upload of that frame. And the compressed forms carry
// their skin and morph data through the decoders: posed mid-animation (where wrong influences or
// deltas would move whole limbs), they render like the plain forms. Measured FLIP means at 96²:
// CesiumMan Draco frame 10 0.0036, AnimatedMorphCube quantized frame 60 0.0012 (the
// quantisation of positions and deltas). Tolerance 0.01, as for the rest pose in
// compressed_meshes_test.cpp.
TEST(Skinning, FramesReposeInPlaceAndCompressedFormsPoseLikeThePlainForms) {
    REQUIRE_ASSETS();
    const auto models = assetRoot() / "models";
    const Scene scene = animatedScene(models / "CesiumMan" / "glTF" / "CesiumMan.gltf", "all");
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    const anim::FrameEvaluator frames(loaded);
    frames.apply(loaded, 0);
    const uint64_t id = loaded.contentId;
    const Image first = sharedRenderer().render(loaded, stats);
    frames.apply(loaded, 10);
    EXPECT_EQ(loaded.contentId, id) << "a new pose must not be new geometry";
    const Image plain = sharedRenderer().render(loaded, stats);
    EXPECT_FALSE(bitIdentical(first, plain)) << "frame 10's pose did not reach the shader";
    EXPECT_TRUE(bitIdentical(plain, sharedRenderer().render(loadFrame(scene, 10), stats)))
        << "re-posing in place differs from a fresh upload of frame 10";

    auto frame = [&](const std::filesystem::path& path, int f) {
        return sharedRenderer().render(loadFrame(animatedScene(path, "all"), f), stats);
    };
    const double draco =
        flipMean(plain, frame(models / "CesiumMan" / "glTF-Draco" / "CesiumMan.gltf", 10));
    const double quantized = flipMean(
        frame(models / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf", 60),
        frame(models / "AnimatedMorphCube" / "glTF-Quantized" / "AnimatedMorphCube.gltf", 60));
    ::testing::Test::RecordProperty("flip_draco", std::to_string(draco));
    ::testing::Test::RecordProperty("flip_quantized", std::to_string(quantized));
    EXPECT_LT(draco, 0.01);
    EXPECT_LT(quantized, 0.01);
}

}  // namespace
}  // namespace pbr::test
