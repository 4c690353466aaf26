// What a batch frame may and may not redo on the device: a material factor change rewrites
// uniforms only (no texture upload), an environment rotation reuses the prefiltered cube, and the
// result equals a render from scratch.
#include <gtest/gtest.h>

#include "image/image_io.h"
#include "render_test_util.h"

namespace pbr::test {
namespace {

// The builtin sphere with a 4×4 base-colour texture, lit by a sky in split-sum mode.
Scene texturedSphere(const std::filesystem::path& dir) {
    Image texture(4, 4, 4);
    for (size_t i = 0; i < texture.pixelCount(); ++i) {
        texture.pixels[i * 4 + 0] = float(i % 4) / 3.0f;
        texture.pixels[i * 4 + 1] = 0.5f;
        texture.pixels[i * 4 + 2] = float(i / 4) / 3.0f;
        texture.pixels[i * 4 + 3] = 1.0f;
    }
    writePng(dir / "checker.png", texture, {});
    Scene scene = darkSphereScene(33);
    scene.environment.kind = EnvironmentKind::Sky;
    scene.render.ibl = IblMode::SplitSum;
    material0(scene).baseColorTexture = dir / "checker.png";
    material0(scene).roughnessFactor = 0.2f;
    return scene;
}

TEST(BatchReuse, MaterialFactorChangeRewritesUniformsOnly) {
    const Scene scene = texturedSphere(testDir());
    RenderStats first;
    LoadedScene loaded = loadScene(scene, first);
    const Image before = sharedRenderer().render(loaded, first);
    EXPECT_GE(first.textureUploads, 1u);

    loaded.models[0].model.materials[0].roughnessFactor = 0.8f;  // what a track does between frames
    RenderStats again;
    const Image after = sharedRenderer().render(loaded, again);
    EXPECT_EQ(again.textureUploads, 0u) << "a factor change re-uploaded textures";
    EXPECT_FALSE(bitIdentical(before, after)) << "the new roughness did not reach the shader";

    Scene changed = scene;
    material0(changed).roughnessFactor = 0.8f;
    EXPECT_TRUE(bitIdentical(after, render(changed)))
        << "in-place update differs from a fresh upload";
}

TEST(BatchReuse, EnvironmentRotationDoesNotRebuildTheEnvironment) {
    const Scene scene = texturedSphere(testDir());
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    const Image before = sharedRenderer().render(loaded, stats);
    loaded.scene.environment.rotationDeg = 90.0f;
    loaded.scene.environment.intensity = 0.5f;
    RenderStats again;
    const Image after = sharedRenderer().render(loaded, again);
    EXPECT_EQ(again.iblCache, "reused") << "rotation or intensity re-prefiltered the environment";
    EXPECT_FALSE(bitIdentical(before, after));
}

TEST(BatchReuse, SlotsHoldTheirFrameWhileTheOtherRenders) {
    Scene scene = darkSphereScene(17);
    scene.lights.push_back(pointLight({0, 0, 3}));
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    const Renderer::Pixels a = sharedRenderer().renderToSlot(loaded, 0, stats);
    std::vector<float> first(a.data, a.data + size_t(a.width) * size_t(a.height) * 4);
    loaded.scene.lights[0].intensity = 3.0f;
    const Renderer::Pixels b = sharedRenderer().renderToSlot(loaded, 1, stats);
    EXPECT_NE(a.data, b.data);
    EXPECT_TRUE(std::equal(first.begin(), first.end(), a.data))
        << "rendering slot 1 overwrote slot 0";
    EXPECT_FALSE(std::equal(first.begin(), first.end(), b.data));
}

// A batch renderer frees the decoded texels once the textures are on the device; later frames,
// even ones that need new pipelines (another MSAA count) and so a new GpuScene, still render the
// same image as a scene uploaded with its texels.
TEST(BatchReuse, ReleasedTexelsAreNotNeededByLaterFrames) {
    struct Release {
        Release() { sharedRenderer().releaseTexelsAfterUpload(true); }
        ~Release() { sharedRenderer().releaseTexelsAfterUpload(false); }
    } release;
    const Scene scene = texturedSphere(testDir());
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    ASSERT_EQ(loaded.models[0].model.images.size(), 1u);
    EXPECT_EQ(loaded.models[0].model.images[0].rgba.size(), size_t(4 * 4 * 4));
    const Image first = sharedRenderer().render(loaded, stats);
    EXPECT_TRUE(loaded.models[0].model.images[0].rgba.empty())
        << "the texels were kept after upload";
    EXPECT_EQ(loaded.models[0].model.images[0].width, 4) << "the size must stay (memory estimates)";

    loaded.scene.render.msaa = 4;
    RenderStats again;
    const Image msaa = sharedRenderer().render(loaded, again);
    EXPECT_EQ(again.textureUploads, 0u);
    Scene changed = scene;
    changed.render.msaa = 4;
    sharedRenderer().releaseTexelsAfterUpload(false);
    EXPECT_TRUE(bitIdentical(msaa, render(changed)))
        << "after the release differs from a fresh upload";
    EXPECT_FALSE(bitIdentical(first, msaa));
}

}  // namespace
}  // namespace pbr::test
