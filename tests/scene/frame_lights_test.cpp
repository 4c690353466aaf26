// The frame's light list (no device): every enabled scene light, then the glTF lights placed by
// their model's transform, up to the documented limit.
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/frame_lights.h"

namespace pbr {
namespace {

TEST(FrameLights, EnabledSceneLightsThenPlacedGltfLights) {
    LoadedScene loaded;
    loaded.scene.lights.resize(3);
    loaded.scene.lights[1].enabled = false;
    loaded.scene.lights[2].position = {1.0f, 2.0f, 3.0f};
    PlacedModel placed;
    placed.model.lights.resize(1);
    placed.model.lights[0].position = {0.0f, 1.0f, 0.0f};
    placed.transform[3] = glm::vec4(10.0f, 0.0f, 0.0f, 1.0f);  // translate +10 X
    loaded.models.push_back(placed);

    std::vector<shader::GpuLight> lights = frameLights(loaded);
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_EQ(glm::vec3(lights[1].positionType), glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(glm::vec3(lights[2].positionType), glm::vec3(10.0f, 1.0f, 0.0f));
    EXPECT_EQ(int(lights[2].cone.z), shader::kFalloffKhr);

    loaded.scene.render.useGltfLights = false;
    EXPECT_EQ(frameLights(loaded).size(), 2u);
}

TEST(FrameLights, MoreThanTheLimitIsAnInputError) {
    LoadedScene loaded;
    loaded.scene.sourceFile = "many.json";
    loaded.scene.lights.resize(size_t(shader::kMaxLights));
    EXPECT_EQ(frameLights(loaded).size(), size_t(shader::kMaxLights));
    loaded.scene.lights.emplace_back();
    try {
        frameLights(loaded);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("many.json: 4097 lights"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pbr
