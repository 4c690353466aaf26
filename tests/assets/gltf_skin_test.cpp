// Skins and morph targets: what the loader reads (influences through flat-shading's vertex
// split, inverse bind matrices, weights), the CPU evaluation (assets/deform.h) against closed
// forms worked out by hand below, and the loader's errors naming the glTF element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "asset_root.h"
#include "assets/deform.h"
#include "assets/gltf_loader.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// Two joints: nodes 1 (at the origin) and its child 2 (at y = 1), both identity rotations at
// rest; inverse bind matrices the inverses of those rest worlds. The mesh (node 0, skin 0) is a
// triangle fan of 4 vertices without normals (so the loader splits them per corner):
// v0 (0,0,0) all joint 0; v1 (0,2,0) all joint 1; v2 (1,1,0) half and half; v3 (1,0,0) joint 0.
struct SkinDoc {
    test::GltfBuilder b;
    std::string joints, weights, ibm;  // accessor indices as text
    std::string meshExtra;             // more members of the primitive
};

SkinDoc twoJointDoc() {
    SkinDoc d;
    d.joints = std::to_string(
        d.b.accessor(d.b.view(std::vector<uint8_t>{0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}),
                     test::kUByte, 4, "VEC4"));
    d.weights = std::to_string(d.b.floats(
        std::vector<glm::vec4>{{1, 0, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}}));
    const std::vector<glm::mat4> ibm = {glm::mat4(1.0f),
                                        glm::translate(glm::mat4(1.0f), {0, -1, 0})};
    d.ibm = std::to_string(
        d.b.accessor(d.b.view(ibm.data(), sizeof(glm::mat4) * 2), test::kFloat, 2, "MAT4"));
    return d;
}

std::filesystem::path write(SkinDoc& d, const std::string& name,
                            const std::string& attributesExtra = "",
                            const std::string& skinJson = "") {
    const int pos = d.b.floats(std::vector<glm::vec3>{{0, 0, 0}, {0, 2, 0}, {1, 1, 0}, {1, 0, 0}});
    const std::string skin =
        skinJson.empty() ? "{\"joints\":[1,2],\"inverseBindMatrices\":" + d.ibm + "}" : skinJson;
    return d.b.write(
        test::testDir(), name,
        "\"meshes\":[{\"primitives\":[{\"mode\":6,\"attributes\":{\"POSITION\":" +
            std::to_string(pos) + ",\"JOINTS_0\":" + d.joints + ",\"WEIGHTS_0\":" + d.weights +
            attributesExtra + "}" + d.meshExtra +
            "}]}],\"nodes\":[{\"name\":\"body\",\"mesh\":0,\"skin\":0,\"translation\":[5,0,0]},"
            "{\"children\":[2]},{\"translation\":[0,1,0]}],\"skins\":[" +
            skin + "],\"scenes\":[{\"nodes\":[0,1]}]");
}

// Node worlds with joint 2 (node 2) turned 90° about +Z: R maps (x, y) to (−y, x).
std::vector<glm::mat4> bentWorlds(const Model& m) {
    std::vector<glm::mat4> locals;
    for (const Node& n : m.nodes) locals.push_back(localMatrix(n));
    locals[2] = glm::translate(glm::mat4(1.0f), {0, 1, 0}) *
                glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1});
    return nodeWorlds(m.nodes, locals);
}

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(GltfSkin, LoadsJointsWeightsAndInverseBindMatrices) {
    SkinDoc d = twoJointDoc();
    const Model m = loadGltf(write(d, "skin.gltf"));
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_FLOAT_EQ(m.skins[0].inverseBind[1][3].y, -1.0f);
    ASSERT_EQ(m.instances.size(), 1u);
    EXPECT_EQ(m.instances[0].skin, 0);
    // The skinned node's own translation (5, 0, 0) is ignored, as the spec requires.
    EXPECT_EQ(m.instances[0].world, glm::mat4(1.0f));
    // No NORMAL: flat shading splits the fan's 2 triangles into 6 corners, influences follow.
    const Primitive& p = m.meshes[0].primitives[0];
    ASSERT_EQ(p.vertices.size(), 6u);
    ASSERT_EQ(p.skin.sets, 1);
    for (size_t v = 0; v < p.vertices.size(); ++v) {
        const glm::vec3 pos = p.vertices[v].position;
        const float w1 = pos == glm::vec3(0, 2, 0) ? 1.0f : pos == glm::vec3(1, 1, 0) ? 0.5f : 0.0f;
        float onJoint1 = 0.0f, total = 0.0f;
        for (int c = 0; c < 4; ++c) {
            total += p.skin.weights[v][c];
            if (p.skin.joints[v][c] == 1) onJoint1 += p.skin.weights[v][c];
        }
        EXPECT_FLOAT_EQ(total, 1.0f) << "vertex " << v;
        EXPECT_FLOAT_EQ(onJoint1, w1) << "vertex " << v;
    }
}

TEST(GltfSkin, RestPoseIsTheBindPose) {
    SkinDoc d = twoJointDoc();
    const Model m = loadGltf(write(d, "rest.gltf"));
    const Primitive& p = m.meshes[0].primitives[0];
    for (size_t v = 0; v < p.vertices.size(); ++v)
        expectNear(deformVertex(p, v, m.instances[0].joints, {}).position, p.vertices[v].position);
    expectNear(m.boundsMin(), {0, 0, 0});
    expectNear(m.boundsMax(), {1, 2, 0});
}

// Joint 2 turned 90° about its origin (0, 1, 0): J1 = T(0,1,0) R T(0,−1,0), J0 = I.
// v1 (0,2,0), all J1: (0,1,0) → R → (−1,0,0) → (−1,1,0). v2 (1,1,0), half each:
// J1 v2 = T(0,1,0) R (1,0,0) = (0,2,0); blend 0.5 (1,1,0) + 0.5 (0,2,0) = (0.5,1.5,0).
// Normals (the face normal, along Z) stay: R turns about Z.
TEST(GltfSkin, TwoJointSkinMatchesTheClosedForm) {
    SkinDoc d = twoJointDoc();
    Model m = loadGltf(write(d, "bent.gltf"));
    poseInstances(m, bentWorlds(m), nullptr);
    const Primitive& p = m.meshes[0].primitives[0];
    const MeshInstance& inst = m.instances[0];
    int checked = 0;
    for (size_t v = 0; v < p.vertices.size(); ++v) {
        const DeformedVertex out = deformVertex(p, v, inst.joints, {});
        const glm::vec3 in = p.vertices[v].position;
        const glm::vec3 want = in == glm::vec3(0, 2, 0)   ? glm::vec3(-1, 1, 0)
                               : in == glm::vec3(1, 1, 0) ? glm::vec3(0.5f, 1.5f, 0)
                                                          : in;
        expectNear(out.position, want);
        expectNear(glm::normalize(out.normal), p.vertices[v].normal);  // the face normal, ±Z
        ++checked;
    }
    EXPECT_EQ(checked, 6);
    // Posed bounds cover the deformed vertices: x from −1 (v1) to 1 (v3), y up to 1.5.
    ASSERT_TRUE(inst.posedBounds);
    expectNear(inst.posedMin, {-1, 0, 0});
    expectNear(inst.posedMax, {1, 1.5f, 0});
}

TEST(GltfSkin, SecondInfluenceSetAddsFourMoreJoints) {
    SkinDoc d = twoJointDoc();
    // Set 1 moves v2's second half onto joint 1 from set 1 instead: WEIGHTS_0 (0.5,0,0,0) +
    // WEIGHTS_1 (0.5 on joint 1).
    d.weights = std::to_string(d.b.floats(
        std::vector<glm::vec4>{{1, 0, 0, 0}, {1, 0, 0, 0}, {0.5f, 0, 0, 0}, {1, 0, 0, 0}}));
    const std::string j1 = std::to_string(d.b.accessor(
        d.b.view(std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}),
        test::kUShort, 4, "VEC4"));
    const std::string w1 = std::to_string(d.b.accessor(
        d.b.view(std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 128, 0, 0, 0, 0, 0, 0, 0}),
        test::kUByte, 4, "VEC4", true));
    Model m = loadGltf(write(d, "eight.gltf", ",\"JOINTS_1\":" + j1 + ",\"WEIGHTS_1\":" + w1));
    poseInstances(m, bentWorlds(m), nullptr);
    const Primitive& p = m.meshes[0].primitives[0];
    ASSERT_EQ(p.skin.sets, 2);
    const float w = 128.0f / 255.0f;  // normalized UNSIGNED_BYTE
    // The weights 0.5 and w are divided by their sum on load: (0.5 (1,1,0) + w (0,2,0)) / (0.5 + w).
    for (size_t v = 0; v < p.vertices.size(); ++v)
        if (p.vertices[v].position == glm::vec3(1, 1, 0))
            expectNear(deformVertex(p, v, m.instances[0].joints, {}).position,
                       glm::vec3(0.5f, 0.5f + 2 * w, 0) / (0.5f + w));
}

TEST(GltfSkin, BadSkinDataNamesTheElement) {
    {
        SkinDoc d = twoJointDoc();
        EXPECT_THAT(test::loadError(write(d, "range.gltf", "", "{\"joints\":[1]}")),
                    HasSubstr("nodes[0] \"body\": mesh 0 primitives[0]: JOINTS index 1 out of "
                              "range of skin 0's 1 joints"));
    }
    {
        SkinDoc d = twoJointDoc();
        d.joints = std::to_string(d.b.floats(std::vector<glm::vec4>(4, glm::vec4(0))));
        EXPECT_THAT(test::loadError(write(d, "jfloat.gltf")),
                    HasSubstr("(JOINTS_0): componentType must be UNSIGNED_BYTE or UNSIGNED_SHORT"));
    }
    {
        SkinDoc d = twoJointDoc();
        d.weights = std::to_string(
            d.b.accessor(d.b.view(std::vector<uint8_t>(16, 1)), test::kUByte, 4, "VEC4"));
        EXPECT_THAT(test::loadError(write(d, "wint.gltf")),
                    HasSubstr("(WEIGHTS_0): componentType must be FLOAT, or "
                              "UNSIGNED_BYTE/UNSIGNED_SHORT normalized"));
    }
    {
        SkinDoc d = twoJointDoc();
        d.weights = std::to_string(d.b.floats(std::vector<glm::vec3>(4, glm::vec3(0))));
        EXPECT_THAT(test::loadError(write(d, "wvec3.gltf")),
                    HasSubstr("(WEIGHTS_0): type must be VEC4"));
    }
    {
        SkinDoc d = twoJointDoc();
        EXPECT_THAT(
            test::loadError(write(d, "ibm.gltf", "",
                                  "{\"joints\":[1,2,0],\"inverseBindMatrices\":" + d.ibm + "}")),
            HasSubstr("skins[0]: accessor 2 (inverseBindMatrices): 2 matrices for 3 joints"));
    }
    {
        SkinDoc d = twoJointDoc();
        EXPECT_THAT(test::loadError(write(d, "joint.gltf", "", "{\"joints\":[1,7]}")),
                    HasSubstr("skins[0]: joints[1] = node 7 out of range (3 nodes)"));
    }
    {
        SkinDoc d = twoJointDoc();
        EXPECT_THAT(test::loadError(write(d, "pair.gltf", ",\"JOINTS_1\":" + d.joints)),
                    HasSubstr("JOINTS_1 and WEIGHTS_1 must come together"));
    }
}

// One triangle with two morph targets: target 0 moves v0 by (0,0,1), target 1 moves v1 by
// (2,0,0) and turns its normal by (1,0,0).
std::filesystem::path morphDoc(const std::string& name, const std::string& meshWeights,
                               const std::string& nodeMore, const std::string& extra = "",
                               int targetsOfSecondPrimitive = -1, int animatedWeightsPerKey = 0) {
    test::GltfBuilder b;
    std::string animation;
    if (animatedWeightsPerKey > 0) {  // a LINEAR weights channel on node 0 with two keys
        const int times = b.scalars(std::vector<float>{0, 1}, test::kFloat);
        const int values =
            b.scalars(std::vector<float>(size_t(2 * animatedWeightsPerKey), 0.5f), test::kFloat);
        animation =
            ",\"animations\":[{\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,"
            "\"path\":\"weights\"}}],\"samplers\":[{\"input\":" +
            std::to_string(times) + ",\"output\":" + std::to_string(values) + "}]}]";
    }
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int nrm = b.floats(std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
    const int d0 = b.floats(std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 0}, {0, 0, 0}});
    const int d1 = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {0, 0, 0}});
    const int n1 = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
    const std::string prim = "{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                             ",\"NORMAL\":" + std::to_string(nrm) +
                             "},\"targets\":[{\"POSITION\":" + std::to_string(d0) +
                             "},{\"POSITION\":" + std::to_string(d1) +
                             ",\"NORMAL\":" + std::to_string(n1) + "}]}";
    std::string second;
    if (targetsOfSecondPrimitive >= 0)
        second = ",{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                 "},\"targets\":[{\"POSITION\":" + std::to_string(d0) + "}]}";
    return b.write(test::testDir(), name,
                   "\"meshes\":[{\"primitives\":[" + prim + second + "]" + meshWeights +
                       "}],\"nodes\":[{\"mesh\":0" + nodeMore + "}],\"scenes\":[{\"nodes\":[0]}]" +
                       extra + animation);
}

TEST(GltfMorph, MeshWeightsAreTheDefaultAndNodeWeightsOverrideThem) {
    {
        const Model m = loadGltf(morphDoc("mesh.gltf", ",\"weights\":[0.5,0.25]", ""));
        const Primitive& p = m.meshes[0].primitives[0];
        ASSERT_EQ(p.targets.size(), 2u);
        EXPECT_EQ(m.instances[0].weights, (std::vector<float>{0.5f, 0.25f}));
        expectNear(deformVertex(p, 0, {}, m.instances[0].weights).position,
                   {0, 0, 0.5f});  // 0.5 · (0,0,1)
        expectNear(deformVertex(p, 1, {}, m.instances[0].weights).position,
                   {1.5f, 0, 0});  // (1,0,0) + 0.25 · (2,0,0)
        expectNear(deformVertex(p, 1, {}, m.instances[0].weights).normal, {0.25f, 0, 1});
        expectNear(m.boundsMax(), {1.5f, 1, 0.5f});  // the morphed triangle's box
    }
    {
        const Model m =
            loadGltf(morphDoc("node.gltf", ",\"weights\":[0.5,0.25]", ",\"weights\":[1,0]"));
        expectNear(deformVertex(m.meshes[0].primitives[0], 0, {}, m.instances[0].weights).position,
                   {0, 0, 1});
    }
    {
        const Model m = loadGltf(morphDoc("none.gltf", "", ""));  // no weights: all zero
        EXPECT_EQ(m.instances[0].weights, (std::vector<float>{0, 0}));
    }
}

TEST(GltfMorph, AnimatedWeightsReplaceTheDefaults) {
    Model m = loadGltf(morphDoc("anim.gltf", ",\"weights\":[0.5,0.25]", ""));
    std::vector<glm::mat4> worlds(1, glm::mat4(1.0f));
    const std::vector<std::vector<float>> animated = {{0.0f, 1.0f}};
    poseInstances(m, worlds, &animated);
    expectNear(deformVertex(m.meshes[0].primitives[0], 0, {}, m.instances[0].weights).position,
               {0, 0, 0});
    expectNear(deformVertex(m.meshes[0].primitives[0], 1, {}, m.instances[0].weights).position,
               {3, 0, 0});
}

TEST(GltfMorph, BadMorphDataNamesTheElement) {
    EXPECT_THAT(test::loadError(morphDoc("mw.gltf", ",\"weights\":[0.5]", "")),
                HasSubstr("meshes[0]: weights has 1 numbers for 2 morph targets"));
    EXPECT_THAT(test::loadError(morphDoc("nw.gltf", "", ",\"weights\":[1,2,3]")),
                HasSubstr("nodes[0]: weights has 3 numbers, mesh 0 has 2 morph targets"));
    // A weights channel of 3 values per key for a mesh of 2 targets.
    EXPECT_THAT(test::loadError(morphDoc("ch.gltf", "", "", "", -1, 3)),
                HasSubstr("animations[0].channels[0]: animates 3 weights of node 0, whose mesh has "
                          "2 morph targets"));
    EXPECT_THAT(test::loadError(morphDoc("two.gltf", "", "", "", 1)),
                HasSubstr("meshes[0] primitives[1]: 1 morph targets, primitives[0] has 2"));
}

TEST(GltfSkin, ASkinOnAMeshWithoutJointsIsIgnoredWithAWarning) {
    const Model m =
        loadGltf(morphDoc("nojoints.gltf", "", ",\"skin\":0", ",\"skins\":[{\"joints\":[0]}]"));
    EXPECT_EQ(m.instances[0].skin, -1);
    EXPECT_TRUE(m.instances[0].joints.empty());
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(
        m.warnings[0],
        HasSubstr(
            "nojoints.gltf: nodes[0]: skin 0 on a mesh without JOINTS_0; drawn without skinning"));
}

TEST(GltfSkin, SampleModelsLoadTheirSkins) {
    REQUIRE_ASSETS();
    const auto models = test::assetRoot() / "models";
    const Model simple = loadGltf(models / "SimpleSkin" / "glTF" / "SimpleSkin.gltf");
    ASSERT_EQ(simple.skins.size(), 1u);
    EXPECT_EQ(simple.skins[0].joints.size(), 2u);
    EXPECT_EQ(simple.instances[0].skin, 0);
    // CesiumMan's Draco form decodes JOINTS_0/WEIGHTS_0 too (its vertices are split and
    // reordered, so compare what they do): posed with the same bent joint, both forms' deformed
    // bounds agree within the Draco position quantisation (0.74 mm; 2 mm allowed).
    Model plain = loadGltf(models / "CesiumMan" / "glTF" / "CesiumMan.gltf");
    Model draco = loadGltf(models / "CesiumMan" / "glTF-Draco" / "CesiumMan.gltf");
    ASSERT_EQ(draco.meshes[0].primitives[0].skin.sets, 1);
    auto bent = [](Model& m) {
        std::vector<glm::mat4> locals;
        for (const Node& n : m.nodes) locals.push_back(localMatrix(n));
        const int joint = m.skins[0].joints[3];
        locals[size_t(joint)] =
            locals[size_t(joint)] * glm::rotate(glm::mat4(1.0f), 1.0f, {1, 0, 0});
        poseInstances(m, nodeWorlds(m.nodes, locals), nullptr);
        return std::pair{m.instances[0].posedMin, m.instances[0].posedMax};
    };
    const auto [plainLo, plainHi] = bent(plain);
    const auto [dracoLo, dracoHi] = bent(draco);
    const auto [restLo, restHi] =
        std::pair{plain.meshes[0].primitives[0].boundsMin, plain.meshes[0].primitives[0].boundsMax};
    EXPECT_GT(glm::length(plainLo - restLo) + glm::length(plainHi - restHi), 0.01f)
        << "the bent joint moved nothing";
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(plainLo[c], dracoLo[c], 2e-3f);
        EXPECT_NEAR(plainHi[c], dracoHi[c], 2e-3f);
    }
    const Model cube =
        loadGltf(models / "AnimatedMorphCube" / "glTF-Quantized" / "AnimatedMorphCube.gltf");
    ASSERT_EQ(cube.meshes[0].primitives[0].targets.size(), 2u);
    EXPECT_FALSE(cube.meshes[0].primitives[0].targets[1].position.empty());
}

}  // namespace
}  // namespace pbr
