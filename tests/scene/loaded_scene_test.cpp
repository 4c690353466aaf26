// Scene loading as the renderer sees it (no device): models that are not drawn must still supply
// what docs/scene-format.md says they keep — "visible: false keeps the model (e.g. for its camera
// or lights) but does not draw it" — and camera.model indexes the scene's models list.
// (Regression tests: both used to fail, fixed in 107d9af.)
#include <gtest/gtest.h>

#include "core/error.h"

#include "scene/camera.h"
#include "scene/loaded_scene.h"
#include "scene_test_util.h"

namespace {

using namespace pbr::test;

pbr::Scene sphereScene() {
    pbr::Scene scene;
    pbr::ModelDesc sphere;
    sphere.builtin = "sphere";
    scene.models.push_back(sphere);
    return scene;
}

pbr::ModelDesc gltfModel(const std::filesystem::path& path) {
    pbr::ModelDesc desc;
    desc.path = path;
    return desc;
}

// A glTF with no geometry, only a perspective camera at (0, 0, 7) looking down −Z.
std::filesystem::path writeCameraGltf(const std::filesystem::path& dir) {
    return writeFile(dir / "camera.gltf",
                     R"({"asset":{"version":"2.0"},
                         "cameras":[{"name":"cam","type":"perspective","perspective":{"yfov":0.5,"znear":0.1,"zfar":50}}],
                         "nodes":[{"camera":0,"translation":[0,0,7]}],"scenes":[{"nodes":[0]}],"scene":0})");
}

TEST(LoadedScene, GltfCameraOfAnInvisibleModel) {
    pbr::Scene scene = sphereScene();
    TempDir dir;
    scene.models.push_back(gltfModel(writeCameraGltf(dir.path)));
    scene.models[1].visible = false;
    scene.camera = {};
    scene.camera.mode = pbr::CameraMode::Gltf;
    scene.camera.model = 1;
    scene.camera.gltfIndex = 0;
    pbr::RenderStats stats;
    const pbr::LoadedScene loaded = pbr::loadScene(scene, stats);
    pbr::CameraMatrices cam;
    ASSERT_NO_THROW(cam = pbr::computeCamera(loaded, 1.0f));
    EXPECT_NEAR(cam.position.z, 7.0f, 1e-5f);
}

// An invisible model before the camera's model shifts LoadedScene::models, so camera.model must
// not be used as an index into it.
TEST(LoadedScene, CameraModelIndexCountsInvisibleModels) {
    pbr::Scene scene = sphereScene();
    pbr::ModelDesc hidden;
    hidden.builtin = "sphere";
    hidden.visible = false;
    scene.models.insert(scene.models.begin(), hidden);          // 0: hidden sphere
    TempDir dir;
    scene.models.push_back(gltfModel(writeCameraGltf(dir.path)));  // 2: the camera
    scene.camera = {};
    scene.camera.mode = pbr::CameraMode::Gltf;
    scene.camera.model = 2;
    scene.camera.gltfIndex = 0;
    pbr::RenderStats stats;
    const pbr::LoadedScene loaded = pbr::loadScene(scene, stats);
    pbr::CameraMatrices cam;
    ASSERT_NO_THROW(cam = pbr::computeCamera(loaded, 1.0f));
    EXPECT_NEAR(cam.position.z, 7.0f, 1e-5f);
}

}  // namespace

namespace {

// The resource ceiling: texture (with mips) and geometry bytes are counted, and a scene above
// the ceiling is a clear input error rather than an allocation failure.
TEST(LoadedScene, MemoryCeilingIsAClearError) {
    pbr::Scene scene;
    pbr::ModelDesc sphere;
    sphere.builtin = "sphere";
    scene.models.push_back(sphere);
    scene.sourceFile = "big.json";
    pbr::RenderStats stats;
    pbr::LoadedScene loaded = pbr::loadScene(scene, stats);
    pbr::ImageData texture;
    texture.width = texture.height = 1024;
    texture.rgba.resize(size_t(1024) * 1024 * 4);
    loaded.models[0].model.images.push_back(texture);
    const size_t bytes = pbr::sceneDeviceBytes(loaded);
    EXPECT_GE(bytes, size_t(1024) * 1024 * 4 * 4 / 3);  // the texture and its mips
    EXPECT_NO_THROW(pbr::checkSceneMemory(loaded, bytes));
    try {
        pbr::checkSceneMemory(loaded, bytes - 1);
        FAIL() << "expected InputError";
    } catch (const pbr::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("big.json"), std::string::npos) << what;
        EXPECT_NE(what.find("ceiling"), std::string::npos) << what;
    }
    loaded.models[0].visible = false;  // invisible models upload nothing
    EXPECT_EQ(pbr::sceneDeviceBytes(loaded), 0u);
}

// The ceiling is checked as models load: with room for three spheres, a scene of 1000 stops at
// models/3 (it used to load every model first: 1000 sphere grids reached 5.1 GB).
TEST(LoadedScene, MemoryCeilingStopsAtTheModelThatCrossesIt) {
    pbr::Scene scene;
    scene.sourceFile = "many.json";
    pbr::ModelDesc sphere;
    sphere.builtin = "sphere";
    scene.models.assign(1000, sphere);
    pbr::Scene one = scene;
    one.models.resize(1);
    pbr::RenderStats stats;
    const size_t sphereBytes = pbr::sceneDeviceBytes(pbr::loadScene(one, stats));
    ASSERT_GT(sphereBytes, 0u);
    try {
        pbr::loadScene(scene, stats, sphereBytes * 3 + sphereBytes / 2);
        FAIL() << "expected InputError";
    } catch (const pbr::InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("many.json:/models/3: with this model (of 1000)", 0), 0u) << what;
        EXPECT_NE(what.find("ceiling"), std::string::npos) << what;
    }
}

}  // namespace
