// glTF animation sampling and node-graph evaluation against closed forms.
#include "anim/node_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "anim_test_util.h"
#include "assets/gltf_loader.h"
#include "core/error.h"

namespace pbr::anim {
namespace {

AnimationChannel channel(AnimationPath path, AnimationInterpolation interp,
                         std::vector<float> times, std::vector<float> values, int components) {
    return {0, path, interp, std::move(times), std::move(values), components};
}

TEST(SampleChannel, LinearStepAndClamping) {
    const auto lin = channel(AnimationPath::Translation, AnimationInterpolation::Linear, {1, 3},
                             {0, 0, 0, 4, -2, 8}, 3);
    float v[3];
    sampleChannel(lin, 2.5f, v);
    EXPECT_FLOAT_EQ(v[0], 3.0f);
    EXPECT_FLOAT_EQ(v[1], -1.5f);
    EXPECT_FLOAT_EQ(v[2], 6.0f);
    sampleChannel(lin, 0.0f, v);  // before the first key: the first value
    EXPECT_EQ(v[0], 0.0f);
    sampleChannel(lin, 9.0f, v);  // after the last: the last
    EXPECT_EQ(v[0], 4.0f);
    const auto step = channel(AnimationPath::Translation, AnimationInterpolation::Step, {1, 3},
                              {0, 0, 0, 4, -2, 8}, 3);
    sampleChannel(step, 2.99f, v);
    EXPECT_EQ(v[0], 0.0f);
    sampleChannel(step, 3.0f, v);
    EXPECT_EQ(v[0], 4.0f);
}

TEST(SampleChannel, LinearRotationIsShortestPathSlerp) {
    // 0° → 90° about +Y: halfway is 45°; the second key written as −q (same rotation) must give
    // the same result, not the long way round.
    const float c = std::cos(glm::radians(45.0f)), s = std::sin(glm::radians(45.0f));
    for (float sign : {1.0f, -1.0f}) {
        const auto rot = channel(AnimationPath::Rotation, AnimationInterpolation::Linear, {0, 1},
                                 {0, 0, 0, 1, 0, sign * s, 0, sign * c}, 4);
        float q[4];
        sampleChannel(rot, 0.5f, q);
        const float half = glm::radians(22.5f);
        EXPECT_NEAR(std::abs(q[1]), std::sin(half), 1e-6f) << sign;
        EXPECT_NEAR(std::abs(q[3]), std::cos(half), 1e-6f) << sign;
        EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-6f);
    }
}

TEST(SampleChannel, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
    // p(t) = t³ on keys t = 0 and 2: values 0 and 8, derivatives 0 and 12. A cubic Hermite
    // segment reproduces a cubic exactly: p(0.5) = 0.125, p(1.5) = 3.375.
    const auto cubic =
        channel(AnimationPath::Translation, AnimationInterpolation::CubicSpline, {0, 2},
                {/*in*/ 0, 0, 0, /*value*/ 0, 0, 0, /*out*/ 0, 0, 0,
                 /*in*/ 12, 0, 0, /*value*/ 8, 0, 0, /*out*/ 12, 0, 0},
                3);
    float v[3];
    sampleChannel(cubic, 0.5f, v);
    EXPECT_NEAR(v[0], 0.125f, 1e-5f);
    sampleChannel(cubic, 1.5f, v);
    EXPECT_NEAR(v[0], 3.375f, 1e-5f);
    sampleChannel(cubic, 2.0f, v);
    EXPECT_EQ(v[0], 8.0f);
}

TEST(NodePose, AnimatedFileMovesChildWithParent) {
    const Model model = loadGltf(test::writeAnimatedTriangle());
    ASSERT_EQ(model.nodes.size(), 2u);
    ASSERT_EQ(model.animations.size(), 2u);
    EXPECT_EQ(model.animations[0].name, "move");
    EXPECT_FLOAT_EQ(model.animations[0].duration, 1.0f);
    ASSERT_EQ(model.instances.size(), 1u);
    EXPECT_EQ(model.instances[0].node, 1);
    EXPECT_EQ(model.nodes[1].parent, 0);

    NodePose pose = restPose(model);
    for (const Animation& a : model.animations) applyAnimation(a, 0.75f, pose);
    const std::vector<glm::mat4> world = worldMatrices(model, pose);
    // Parent at x = 1.5; child turned 90° about +Y (STEP at 0.5) and scaled by the cubic
    // 1 + 2(3s² − 2s³) at s = 0.75: 1 + 2·0.84375 = 2.6875.
    const float k = 2.6875f;
    const glm::mat4 expected =
        glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0, 0)) *
        glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0)) *
        glm::scale(glm::mat4(1.0f), glm::vec3(k));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(world[1][c][r], expected[c][r], 1e-5f) << c << "," << r;

    Model placed = model;
    placeByNodes(placed, world);
    EXPECT_NEAR(placed.instances[0].world[3][0], 1.5f, 1e-6f);
}

TEST(NodePose, RestPoseGivesTheLoadersWorldMatrices) {
    const Model model = loadGltf(test::writeAnimatedTriangle());
    const std::vector<glm::mat4> world = worldMatrices(model, restPose(model));
    EXPECT_EQ(world[1], model.instances[0].world);  // bit-identical: the same T·R·S code
}

TEST(GltfAnimation, BadChannelsAreErrorsNamingTheElement) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int times = b.scalars(std::vector<float>{1.0f, 0.5f}, test::kFloat);  // decreasing
    const int values = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}});
    const auto path = b.write(
        test::testDir(), "bad_anim.gltf",
        test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}",
                              "\"animations\":[{\"samplers\":[{\"input\":" + std::to_string(times) +
                                  ",\"output\":" + std::to_string(values) +
                                  "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":"
                                  "\"translation\"}}]}]"));
    try {
        loadGltf(path);
        FAIL() << "decreasing key times accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("animations[0].samplers[0]"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("increase"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pbr::anim
