// Tangent generation: direction along +U, handedness, degenerate UVs, and agreement with the
// tangents shipped in NormalTangentMirrorTest.
#include <gtest/gtest.h>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "assets/tangents.h"

namespace pbr {
namespace {

// A unit quad in the XY plane facing +Z; uv(x, y) gives each corner's UV.
template <class Uv>
std::vector<Vertex> quad(Uv uv) {
    std::vector<Vertex> v(4);
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        v[i].position = glm::vec3(corners[i], 0.0f);
        v[i].normal = {0, 0, 1};
        v[i].tangent = {0, 0, 0, 0};
        v[i].uv0 = uv(corners[i]);
    }
    return v;
}
const std::vector<uint32_t> kQuad = {0, 1, 2, 0, 2, 3};

void expectTangent(const std::vector<Vertex>& v, glm::vec3 t, float w) {
    for (size_t i = 0; i < v.size(); ++i) {
        EXPECT_NEAR(v[i].tangent.x, t.x, 1e-5f) << "vertex " << i;
        EXPECT_NEAR(v[i].tangent.y, t.y, 1e-5f) << "vertex " << i;
        EXPECT_NEAR(v[i].tangent.z, t.z, 1e-5f) << "vertex " << i;
        EXPECT_EQ(v[i].tangent.w, w) << "vertex " << i;
    }
}

TEST(Tangents, QuadTangentFollowsU) {
    // glTF UVs: u to the right, v down the image, so the image's top (v = 0) is at y = 1.
    auto v = quad([](glm::vec2 p) { return glm::vec2(p.x, 1.0f - p.y); });
    generateTangents(v, kQuad, 0);
    // cross(n, t) * w = +Y = the image's up: w = +1.
    expectTangent(v, {1, 0, 0}, 1.0f);
}

TEST(Tangents, MirroredUvsFlipTheSign) {
    auto v = quad([](glm::vec2 p) { return glm::vec2(1.0f - p.x, 1.0f - p.y); });  // u mirrored
    generateTangents(v, kQuad, 0);
    expectTangent(v, {-1, 0, 0}, -1.0f);
    auto flippedV = quad([](glm::vec2 p) { return glm::vec2(p.x, p.y); });  // v mirrored
    generateTangents(flippedV, kQuad, 0);
    expectTangent(flippedV, {1, 0, 0}, -1.0f);
}

TEST(Tangents, RotatedUvsAndSecondUvSet) {
    // u runs along +Y: the tangent does too.
    auto v = quad([](glm::vec2) { return glm::vec2(0.0f); });
    const glm::vec2 uv1[4] = {{1, 1}, {1, 0}, {0, 0}, {0, 1}};
    for (int i = 0; i < 4; ++i) v[i].uv1 = uv1[i];
    generateTangents(v, kQuad, 1);
    expectTangent(v, {0, -1, 0}, 1.0f);
}

TEST(Tangents, OrthogonalToTheNormalAndDegenerateUvsHandled) {
    auto v = quad([](glm::vec2 p) { return glm::vec2(p.x, 1.0f - p.y); });
    for (Vertex& x : v) x.normal = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f));  // tilted normals
    generateTangents(v, kQuad, 0);
    for (const Vertex& x : v) {
        EXPECT_NEAR(glm::dot(glm::vec3(x.tangent), x.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec3(x.tangent)), 1.0f, 1e-5f);
        EXPECT_GT(x.tangent.x, 0.9f);
    }
    // All UVs equal: no contribution, yet a finite unit tangent perpendicular to the normal.
    auto flat = quad([](glm::vec2) { return glm::vec2(0.5f); });
    generateTangents(flat, kQuad, 0);
    for (const Vertex& x : flat) {
        EXPECT_NEAR(glm::length(glm::vec3(x.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(x.tangent), x.normal), 0.0f, 1e-5f);
        EXPECT_TRUE(x.tangent.w == 1.0f || x.tangent.w == -1.0f);
    }
}

TEST(Tangents, MissingOnesAreMadeForMaterialsThatGainAHeightOrNormalMap) {
    // A model as a loader leaves it: no tangents, materials without tangent-space maps. Giving
    // material 0 a height map afterwards (a scene override) makes its primitive need a frame.
    Model model;
    model.materials.resize(2);
    model.meshes.resize(1);
    for (int m = 0; m < 2; ++m) {
        Primitive prim;
        prim.vertices = quad([](glm::vec2 p) { return glm::vec2(p.x, 1.0f - p.y); });
        prim.indices = kQuad;
        prim.material = m;
        model.meshes[0].primitives.push_back(prim);
    }
    generateMissingTangents(model);
    EXPECT_FALSE(model.meshes[0].primitives[0].hasTangents) << "nothing needs a frame yet";
    model.materials[0].height.texture.image = 0;
    generateMissingTangents(model);
    ASSERT_TRUE(model.meshes[0].primitives[0].hasTangents);
    expectTangent(model.meshes[0].primitives[0].vertices, {1, 0, 0}, 1.0f);
    EXPECT_FALSE(model.meshes[0].primitives[1].hasTangents) << "material 1 has no map";
    model.materials[1].normal.image = 0;
    generateMissingTangents(model);
    EXPECT_TRUE(model.meshes[0].primitives[1].hasTangents);
}

TEST(Tangents, AgreeWithSuppliedTangentsOfNormalTangentMirrorTest) {
    const auto root = test::assetRoot();
    if (root.empty()) GTEST_SKIP() << "shared assets not found: set PBRENDER_ASSET_ROOT";
    const Model m = loadGltf(root / "models/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf");
    size_t total = 0, agree = 0;
    for (const Mesh& mesh : m.meshes) {
        for (const Primitive& p : mesh.primitives) {
            ASSERT_TRUE(p.hasTangents);
            std::vector<Vertex> regenerated = p.vertices;
            generateTangents(regenerated, p.indices, 0);
            for (size_t i = 0; i < p.vertices.size(); ++i) {
                ++total;
                const glm::vec4 a = p.vertices[i].tangent, b = regenerated[i].tangent;
                if (glm::dot(glm::normalize(glm::vec3(a)), glm::vec3(b)) > 0.9f && a.w == b.w) ++agree;
            }
        }
    }
    ASSERT_GT(total, 1000u);
    RecordProperty("agreeing_vertices", std::to_string(agree) + " of " + std::to_string(total));
    // MikkTSpace splits vertices we merely average, so a few seam vertices may differ.
    EXPECT_GT(double(agree) / double(total), 0.95) << agree << " of " << total << " agree";
}

}  // namespace
}  // namespace pbr
