// Parallax occlusion mapping on the device (shaders/shared/parallax.h through pbr.frag), checked
// against closed forms worked out here:
// - a constant height h shifts every texture lookup by (1 − h)·scale·(−v_t, v_b)/v_n, the view
//   direction v in the tangent frame, per pixel (the `parallax` debug view shows the offset);
// - a wall in the height map shadows the floor before it exactly where the light's ray through
//   the relief meets the wall (the `shadow` view: the first light's visibility);
// - heightScale 0 and render.parallax false render bit-identically to no height map.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <functional>

#include "render_test_util.h"

namespace {

using namespace pbr::test;
namespace fs = std::filesystem;

// A single-channel 8-bit PNG of size × size texels, value(u) per column (u at the texel centre).
fs::path writeParallaxTestHeight(const fs::path& dir, const std::string& name, int size,
                                 const std::function<uint8_t(float)>& value) {
    std::vector<uint8_t> texels(size_t(size) * size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            texels[size_t(y) * size + x] = value((float(x) + 0.5f) / float(size));
    const fs::path file = dir / name;
    auto out = OIIO::ImageOutput::create("png");
    EXPECT_TRUE(out &&
                out->open(file.string(), OIIO::ImageSpec(size, size, 1, OIIO::TypeDesc::UINT8)));
    out->write_image(OIIO::TypeDesc::UINT8, texels.data());
    out->close();
    return file;
}

// The quad of writeQuadGltf (z = 0 facing +Z, u = (x + 1)/2, v = (1 − y)/2, no TANGENT: the
// height override makes the loader generate them: T = +X, B = +Y) with a height map.
pbr::Scene parallaxQuadScene(const fs::path& dir, const fs::path& height, float scale) {
    pbr::Scene scene = darkSphereScene();
    scene.models = {gltfModel(writeQuadGltf(dir))};
    pbr::MaterialOverride& m = material0(scene);
    m.heightTexture = height;
    m.heightScale = scale;
    return scene;
}

TEST(ParallaxRender, ConstantHeightOffsetIsTheClosedFormPerPixel) {
    const fs::path dir = testDir();  // (each call empties it)
    const uint8_t level = 102;       // h = 0.4 exactly in 8 bits
    const float h = float(level) / 255.0f, scale = 0.08f;
    const fs::path height =
        writeParallaxTestHeight(dir, "parallax_constant.png", 8, [&](float) { return level; });
    for (const glm::vec3 eye : {glm::vec3(0.0f, 0.0f, 4.0f), glm::vec3(2.0f, 1.2f, 3.0f)}) {
        pbr::Scene scene = parallaxQuadScene(dir, height, scale);
        scene.camera.position = eye;
        scene.render.view = pbr::DebugView::Parallax;
        const pbr::Image image = render(scene);
        const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
        int checked = 0, off = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const Ray ray = pixelRay(cam, x, y, image.width, image.height);
                const glm::vec3 p = ray.origin + ray.dir * (-ray.origin.z / ray.dir.z);
                if (std::abs(p.x) > 0.95f || std::abs(p.y) > 0.95f)
                    continue;  // away from the quad's edges
                const glm::vec3 v = glm::normalize(cam.position - p);
                // Offset / scale · ½ + ½ (the view's encoding), depth 1 − h.
                const glm::vec3 want(0.5f + 0.5f * (1.0f - h) * -v.x / v.z,
                                     0.5f + 0.5f * (1.0f - h) * v.y / v.z, 1.0f - h);
                const glm::vec4 got = pixel(image, x, y);
                ++checked;
                for (int c = 0; c < 3; ++c)
                    if (std::abs(got[c] - want[c]) > 2e-3f && ++off <= 5)
                        ADD_FAILURE()
                            << "eye " << eye.x << "," << eye.y << "," << eye.z << " pixel " << x
                            << "," << y << " channel " << c << ": " << got[c] << " != " << want[c];
            }
        EXPECT_GT(checked, 1500);
        EXPECT_EQ(off, 0);
    }
}

TEST(ParallaxRender, AWallShadowsTheFloorWhereTheLightRayMeetsIt) {
    const fs::path dir = testDir();  // (each call empties it)
    // Height 0 (the floor) for u < 0.5, 1 (the top) from u = 0.5 on: the wall stands at x = 0. A
    // directional light from +X at tan θ = 2 off the normal; with scale 0.1 the ray from the floor
    // rises through the relief in 0.2 of u: floor within 0.2 of the wall (x in (−0.4, 0)) sees the
    // wall, and within 0.129 (x > −0.258) fully (occlusion (1 − f)² ≥ 1/8 at f ≤ 0.646).
    const fs::path height = writeParallaxTestHeight(dir, "parallax_wall.png", 64,
                                                    [](float u) { return u < 0.5f ? 0 : 255; });
    pbr::Scene scene = parallaxQuadScene(dir, height, 0.1f);
    scene.camera.position = {0.0f, 0.0f,
                             12.0f};  // nearly orthographic: the view offset stays < 0.005
    scene.camera.fovDeg = 11.0f;
    scene.render.shadows = false;  // only the relief's own shadow
    scene.render.view = pbr::DebugView::Shadow;
    pbr::LightDesc light;
    light.type = pbr::LightType::Directional;
    light.direction = glm::normalize(glm::vec3(-2.0f, 0.0f, -1.0f));
    scene.lights = {light};
    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
    const auto shadowAt = [&](float x) {
        const glm::ivec2 px = projectToPixel(cam, {x, 0.0f, 0.0f}, image.width, image.height);
        return pixel(image, px.x, px.y).r;
    };
    for (float x : {-0.9f, -0.7f, -0.5f}) EXPECT_EQ(shadowAt(x), 1.0f) << "open floor at x " << x;
    for (float x : {-0.2f, -0.12f, -0.05f})
        EXPECT_LT(shadowAt(x), 0.02f) << "floor by the wall at x " << x;
    EXPECT_GT(shadowAt(-0.33f), 0.05f) << "the penumbra";
    EXPECT_LT(shadowAt(-0.33f), 0.95f) << "the penumbra";
    for (float x : {0.1f, 0.5f, 0.9f}) EXPECT_EQ(shadowAt(x), 1.0f) << "top of the wall at x " << x;
    // Light from −X: the floor is open toward it, the wall's own top lit too.
    scene.lights[0].direction = glm::normalize(glm::vec3(2.0f, 0.0f, -1.0f));
    const pbr::Image away = render(scene);
    const glm::ivec2 px = projectToPixel(cam, {-0.1f, 0.0f, 0.0f}, image.width, image.height);
    EXPECT_EQ(pixel(away, px.x, px.y).r, 1.0f);
}

TEST(ParallaxRender, ZeroScaleAndTheSwitchesRenderAsWithoutAHeightMap) {
    const fs::path dir = testDir();  // (each call empties it)
    const fs::path height = writeParallaxTestHeight(dir, "parallax_ramp.png", 32,
                                                    [](float u) { return uint8_t(u * 255.0f); });
    pbr::Scene plain = parallaxQuadScene(dir, height, 0.1f);
    plain.models[0].materials.clear();
    material0(plain).baseColorTexture = height;  // the ramp as colour: a shift shows
    plain.lights = {pointLight({1.0f, 1.0f, 3.0f}, 1.0f, 3.0f)};
    plain.render.view = pbr::DebugView::Final;
    const pbr::Image reference = render(plain);
    const auto withHeight = [&](float scale) {
        pbr::Scene s = plain;
        material0(s).heightTexture = height;
        material0(s).heightScale = scale;
        return s;
    };
    EXPECT_FALSE(bitIdentical(render(withHeight(0.1f)), reference))
        << "the relief shadows and shifts";
    EXPECT_TRUE(bitIdentical(render(withHeight(0.0f)), reference)) << "heightScale 0";
    pbr::Scene off = withHeight(0.1f);
    off.render.parallax = false;
    EXPECT_TRUE(bitIdentical(render(off), reference)) << "render.parallax false";
    off = withHeight(0.1f);
    off.models[0].parallax = false;
    EXPECT_TRUE(bitIdentical(render(off), reference)) << "models[0].parallax false";
}

}  // namespace
