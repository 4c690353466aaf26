// POINTS, LINES, LINE_LOOP and LINE_STRIP primitives: loops and strips expand to segment lists
// (expected pairs written out by hand from the glTF spec's definitions), points keep their
// indices, and points and lines without NORMAL are unlit rather than flat-shaded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "gltf_builder.h"

namespace pbr {
namespace {

using test::GltfBuilder;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::vector<glm::vec3> kSquareCorners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

// One primitive of `mode` over the four corners, with `indices` (none when empty).
Model loadPointLinePrimitive(int mode, const std::vector<uint16_t>& indices, bool normals = false,
                             const std::string& more = "") {
    GltfBuilder b;
    const int pos = b.floats(kSquareCorners);
    std::string attributes = "\"POSITION\":" + std::to_string(pos);
    if (normals)
        attributes +=
            ",\"NORMAL\":" + std::to_string(b.floats(std::vector<glm::vec3>(4, {0, 0, 1})));
    std::string members = "\"attributes\":{" + attributes + "},\"mode\":" + std::to_string(mode);
    if (!indices.empty())
        members += ",\"indices\":" + std::to_string(b.scalars(indices, test::kUShort));
    return loadGltf(b.write(test::testDir(), "prim.gltf", test::singlePrimitive(members, more)));
}

const Primitive& firstPrimitive(const Model& m) {
    EXPECT_EQ(m.meshes.at(0).primitives.size(), 1u);
    return m.meshes.at(0).primitives.at(0);
}

TEST(GltfPointLine, LineStripBecomesConsecutiveSegments) {
    const Model m = loadPointLinePrimitive(3, {3, 0, 2, 1});
    const Primitive& p = firstPrimitive(m);
    EXPECT_EQ(p.topology, Topology::Lines);
    EXPECT_THAT(p.indices, ElementsAre(3u, 0u, 0u, 2u, 2u, 1u));
    EXPECT_EQ(p.vertices.size(), 4u);  // no corner duplication: lines are not flat-shaded
    EXPECT_EQ(m.triangleCount(), 0u);
}

TEST(GltfPointLine, LineLoopAddsTheClosingSegment) {
    const Model m = loadPointLinePrimitive(2, {3, 0, 2, 1});
    EXPECT_THAT(firstPrimitive(m).indices, ElementsAre(3u, 0u, 0u, 2u, 2u, 1u, 1u, 3u));
    // Without indices: the vertices in order, closed back to vertex 0.
    EXPECT_THAT(firstPrimitive(loadPointLinePrimitive(2, {})).indices,
                ElementsAre(0u, 1u, 1u, 2u, 2u, 3u, 3u, 0u));
}

TEST(GltfPointLine, LinesKeepTheirPairsAndDropAnOddIndex) {
    const Model m = loadPointLinePrimitive(1, {0, 1, 2, 3, 1});
    EXPECT_THAT(firstPrimitive(m).indices, ElementsAre(0u, 1u, 2u, 3u));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(m.warnings[0], HasSubstr("primitives[0]: 5 LINES indices is not a multiple of 2"));
}

TEST(GltfPointLine, PointsKeepTheirIndices) {
    const Model m = loadPointLinePrimitive(0, {2, 0, 3});
    const Primitive& p = firstPrimitive(m);
    EXPECT_EQ(p.topology, Topology::Points);
    EXPECT_THAT(p.indices, ElementsAre(2u, 0u, 3u));
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_THAT(firstPrimitive(loadPointLinePrimitive(0, {})).indices, ElementsAre(0u, 1u, 2u, 3u));
}

// glTF "Point and Line Materials": no NORMAL → unlit (base colour + emissive); NORMAL → lit.
TEST(GltfPointLine, NormalsDecideWhetherPointsAndLinesAreLit) {
    EXPECT_FALSE(firstPrimitive(loadPointLinePrimitive(1, {0, 1})).lit);
    EXPECT_FALSE(firstPrimitive(loadPointLinePrimitive(0, {0})).lit);
    const Model withNormals = loadPointLinePrimitive(1, {0, 1}, true);
    EXPECT_TRUE(firstPrimitive(withNormals).lit);
    EXPECT_EQ(firstPrimitive(withNormals).vertices[1].normal, glm::vec3(0, 0, 1));
    // Triangles without NORMAL stay lit (flat normals).
    EXPECT_TRUE(firstPrimitive(loadPointLinePrimitive(4, {0, 1, 2})).lit);
}

// Without TANGENT a line's normal map is ignored (glTF), so no tangents are generated for it.
TEST(GltfPointLine, LinesGetNoGeneratedTangents) {
    const std::string normalMapped =
        "\"materials\":[{\"normalTexture\":{\"index\":0}}],\"textures\":[{\"source\":0}],"
        "\"images\":[{\"uri\":\"data:image/png;base64," +
        std::string(test::kPngRgb2x1Base64) + "\"}]";
    GltfBuilder b;
    const int pos = b.floats(kSquareCorners), nrm = b.floats(std::vector<glm::vec3>(4, {0, 0, 1}));
    const int uv = b.floats(std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    auto load = [&](int mode) {
        const std::string attrs = "\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                  ",\"NORMAL\":" + std::to_string(nrm) +
                                  ",\"TEXCOORD_0\":" + std::to_string(uv) + "}";
        return loadGltf(
            b.write(test::testDir(), "nm.gltf",
                    test::singlePrimitive(
                        attrs + ",\"material\":0,\"mode\":" + std::to_string(mode), normalMapped)));
    };
    EXPECT_FALSE(firstPrimitive(load(3)).hasTangents);
    EXPECT_TRUE(firstPrimitive(load(6)).hasTangents);  // the same as a fan of triangles: generated
}

TEST(GltfPointLine, MeshPrimitiveModesLoadsEveryMode) {
    REQUIRE_ASSETS();
    const Model m =
        loadGltf(test::assetRoot() / "models/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    ASSERT_EQ(m.meshes.size(), 7u);
    // The README's index lists: 7 points; 6 segments; a loop and a strip of 7 indices (7 and 6
    // segments); 6 triangles; a strip of 6 indices (4 triangles); a fan of 8 (6 triangles).
    const std::pair<Topology, size_t> expected[7] = {
        {Topology::Points, 7},    {Topology::Lines, 12},     {Topology::Lines, 14},
        {Topology::Lines, 12},    {Topology::Triangles, 18}, {Topology::Triangles, 12},
        {Topology::Triangles, 18}};
    for (size_t i = 0; i < 7; ++i) {
        ASSERT_EQ(m.meshes[i].primitives.size(), 1u) << m.meshes[i].name;
        EXPECT_EQ(m.meshes[i].primitives[0].topology, expected[i].first) << m.meshes[i].name;
        EXPECT_EQ(m.meshes[i].primitives[0].indices.size(), expected[i].second) << m.meshes[i].name;
    }
    EXPECT_EQ(m.triangleCount(), 16u);
}

}  // namespace
}  // namespace pbr
