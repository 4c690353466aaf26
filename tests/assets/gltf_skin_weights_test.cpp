// Skin weights that do not sum to 1 (quantized exports) are divided by their sum on load, so the
// blend stays affine on the CPU (assets/deform.h) as on the GPU; weights that sum to 0 leave the
// vertex at its rest position, with a warning. Expected values worked out by hand below.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/deform.h"
#include "assets/gltf_loader.h"
#include "gltf_builder.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// Joint 0 = node 1 at the origin, joint 1 = node 2 at (1, 0, 0); no inverse bind matrices, so
// the joint matrices are I and T(1, 0, 0). A POINTS primitive (so the loader keeps its vertices
// as they are): v0 (0,0,0) weights 0.25/0.25; v1 (0,1,0) all 0; v2 (2,0,0) 0.5/0.3; v3 (0,0,1) 1/0.
Model loadWeightedPoints(int weightsType = test::kFloat) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 1}});
    const int joints =
        b.accessor(b.view(std::vector<uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}),
                   test::kUByte, 4, "VEC4");
    int weights = 0;
    if (weightsType == test::kFloat) {
        weights = b.floats(std::vector<glm::vec4>{
            {0.25f, 0.25f, 0, 0}, {0, 0, 0, 0}, {0.5f, 0.3f, 0, 0}, {1, 0, 0, 0}});
    } else {  // normalized UNSIGNED_BYTE: 64/255 twice, 0, 128/255 + 77/255, 255/255
        weights = b.accessor(
            b.view(std::vector<uint8_t>{64, 64, 0, 0, 0, 0, 0, 0, 128, 77, 0, 0, 255, 0, 0, 0}),
            test::kUByte, 4, "VEC4", true);
    }
    return loadGltf(
        b.write(test::testDir(), "weights.gltf",
                "\"meshes\":[{\"primitives\":[{\"mode\":0,\"attributes\":{\"POSITION\":" +
                    std::to_string(pos) + ",\"JOINTS_0\":" + std::to_string(joints) +
                    ",\"WEIGHTS_0\":" + std::to_string(weights) +
                    "}}]}],\"nodes\":[{\"mesh\":0,\"skin\":0},{},{\"translation\":[1,0,0]}],"
                    "\"skins\":[{\"joints\":[1,2]}],\"scenes\":[{\"nodes\":[0,1,2]}]"));
}

std::vector<glm::mat4> restJoints(const Model& m) {
    std::vector<glm::mat4> locals;
    for (const Node& n : m.nodes) locals.push_back(localMatrix(n));
    return jointMatrices(m.skins.at(0), nodeWorlds(m.nodes, locals));
}

TEST(GltfSkinWeights, WeightsAreDividedByTheirSum) {
    const Model m = loadWeightedPoints();
    const SkinInfluences& skin = m.meshes.at(0).primitives.at(0).skin;
    ASSERT_EQ(skin.weights.size(), 4u);
    EXPECT_EQ(skin.weights[0], glm::vec4(0.5f, 0.5f, 0, 0));
    EXPECT_FLOAT_EQ(skin.weights[2].x, 0.625f);         // 0.5 / 0.8
    EXPECT_FLOAT_EQ(skin.weights[2].y, 0.375f);         // 0.3 / 0.8
    EXPECT_EQ(skin.weights[3], glm::vec4(1, 0, 0, 0));  // already 1: unchanged
    EXPECT_EQ(skin.weights[1], glm::vec4(0.0f));        // all 0: kept (drawn unskinned)
}

TEST(GltfSkinWeights, QuantizedWeightsAreRenormalisedToo) {
    const Model m = loadWeightedPoints(test::kUByte);
    const SkinInfluences& skin = m.meshes.at(0).primitives.at(0).skin;
    EXPECT_FLOAT_EQ(skin.weights[0].x, 0.5f);
    EXPECT_FLOAT_EQ(skin.weights[2].x, 128.0f / 205.0f);
    EXPECT_FLOAT_EQ(skin.weights[2].y, 77.0f / 205.0f);
}

// p' = Σ wᵢ Jᵢ p with the weights divided by their sum: v0 = 0.5 p + 0.5 (p + (1,0,0)) = (0.5,0,0)
// (raw weights would give (0.25,0,0)); v2 = (2,0,0) + 0.375 (1,0,0); v1 (weights 0) stays put.
TEST(GltfSkinWeights, DeformedPositionsAreTheAffineBlend) {
    const Model m = loadWeightedPoints();
    const Primitive& prim = m.meshes.at(0).primitives.at(0);
    const std::vector<glm::mat4> joints = restJoints(m);
    EXPECT_EQ(joints.at(1)[3], glm::vec4(1, 0, 0, 1));
    const glm::vec3 v0 = deformVertex(prim, 0, joints, {}).position;
    const glm::vec3 v2 = deformVertex(prim, 2, joints, {}).position;
    EXPECT_FLOAT_EQ(v0.x, 0.5f);
    EXPECT_FLOAT_EQ(v2.x, 2.375f);
    EXPECT_EQ(deformVertex(prim, 1, joints, {}).position, glm::vec3(0, 1, 0));
    EXPECT_EQ(deformVertex(prim, 3, joints, {}).position, glm::vec3(0, 0, 1));
}

TEST(GltfSkinWeights, ZeroWeightsAreWarnedAbout) {
    const Model m = loadWeightedPoints();
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(m.warnings[0],
                HasSubstr("primitives[0]: 1 vertices have joint weights that sum to 0"));
}

}  // namespace
}  // namespace pbr
