// Mesh decoding: triangle modes (points and lines: gltf_point_line_test.cpp), index types,
// normalized and sparse accessors, strides, flat normals and the bounds checks that keep malformed
// files from reading out of bounds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/gltf_loader.h"
#include "core/error.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using test::GltfBuilder;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::vector<glm::vec3> kFourPoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
const std::vector<glm::vec3> kUpNormals(4, glm::vec3(0, 0, 1));

using test::loadError;

const Primitive& onlyPrimitive(const Model& m) {
    EXPECT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes.at(0).primitives.size(), 1u);
    return m.meshes.at(0).primitives.at(0);
}

TEST(GltfMesh, TriangleStripAlternatesWinding) {
    GltfBuilder b;
    const int pos = b.floats(kFourPoints), nrm = b.floats(kUpNormals);
    const int idx = b.scalars(std::vector<uint16_t>{0, 1, 2, 3}, test::kUShort);
    const auto path = b.write(test::testDir(), "strip.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"NORMAL\":" + std::to_string(nrm) +
                                                    "},\"indices\":" + std::to_string(idx) + ",\"mode\":5"));
    const Model m = loadGltf(path);
    // glTF: even i → (i, i+1, i+2), odd i → (i, i+2, i+1); both triangles face +Z.
    EXPECT_THAT(onlyPrimitive(m).indices, ElementsAre(0u, 1u, 2u, 1u, 3u, 2u));
    const auto& v = onlyPrimitive(m).vertices;
    const auto& ix = onlyPrimitive(m).indices;
    for (size_t t = 0; t < ix.size(); t += 3) {
        const glm::vec3 n = glm::cross(v[ix[t + 1]].position - v[ix[t]].position,
                                       v[ix[t + 2]].position - v[ix[t]].position);
        EXPECT_GT(n.z, 0.0f) << "triangle " << t / 3;
    }
}

TEST(GltfMesh, TriangleFanNonIndexed) {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}});
    const auto path = b.write(test::testDir(), "fan.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    "},\"mode\":6"));
    const Model m = loadGltf(path);
    // No NORMAL: flat shading duplicates corners, so check the positions the corners came from.
    const Primitive& p = onlyPrimitive(m);
    ASSERT_EQ(p.indices.size(), 9u);
    const glm::vec3 expected[9] = {{1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {0, 0, 0}};
    for (size_t i = 0; i < 9; ++i) EXPECT_EQ(p.vertices[p.indices[i]].position, expected[i]) << i;
}

TEST(GltfMesh, IndexComponentTypes) {
    for (int type : {test::kUByte, test::kUShort, test::kUInt}) {
        GltfBuilder b;
        const int pos = b.floats(kFourPoints), nrm = b.floats(kUpNormals);
        int idx = -1;
        if (type == test::kUByte) idx = b.scalars(std::vector<uint8_t>{3, 2, 1, 0, 1, 2}, type);
        if (type == test::kUShort) idx = b.scalars(std::vector<uint16_t>{3, 2, 1, 0, 1, 2}, type);
        if (type == test::kUInt) idx = b.scalars(std::vector<uint32_t>{3, 2, 1, 0, 1, 2}, type);
        const auto path = b.write(test::testDir(), "idx.gltf",
                                  test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                        ",\"NORMAL\":" + std::to_string(nrm) +
                                                        "},\"indices\":" + std::to_string(idx)));
        const Model m = loadGltf(path);
        EXPECT_THAT(onlyPrimitive(m).indices, ElementsAre(3u, 2u, 1u, 0u, 1u, 2u)) << "componentType " << type;
        EXPECT_EQ(m.triangleCount(), 2u);
    }
}

TEST(GltfMesh, IndexBeyondVertexCountNamesAccessor) {
    GltfBuilder b;
    const int pos = b.floats(kFourPoints);
    const int idx = b.scalars(std::vector<uint16_t>{0, 1, 9000}, test::kUShort);
    const auto path = b.write(test::testDir(), "Helmet.gltf",
                              "\"meshes\":[{\"name\":\"helmet\",\"primitives\":[{\"attributes\":{\"POSITION\":" +
                                  std::to_string(pos) + "},\"indices\":" + std::to_string(idx) +
                                  "}]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]");
    const std::string err = loadError(path);
    EXPECT_THAT(err, HasSubstr("Helmet.gltf: meshes[0] \"helmet\" primitives[0]: accessor 1 (indices): "
                               "index 9000 >= vertex count 4"));
}

TEST(GltfMesh, AccessorBeyondBufferViewIsAnError) {
    GltfBuilder b;
    const int v = b.view(kFourPoints);
    const int pos = b.accessor(v, test::kFloat, 5, "VEC3");  // one element more than the view holds
    const auto path = b.write(test::testDir(), "short.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}"));
    EXPECT_THAT(loadError(path), HasSubstr("accessor 0 (POSITION): 5 elements of 12 bytes"));
}

TEST(GltfMesh, WrongAccessorTypeIsAnError) {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}});
    const auto path = b.write(test::testDir(), "vec2pos.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}"));
    EXPECT_THAT(loadError(path), HasSubstr("accessor 0 (POSITION): type must be VEC3"));
}

TEST(GltfMesh, NormalizedIntegerUvsAndColours) {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = b.accessor(b.view(std::vector<uint16_t>{0, 65535, 32768, 0, 65535, 65535}), test::kUShort, 3,
                              "VEC2", true);
    const int uv1 = b.accessor(b.view(std::vector<uint8_t>{255, 0, 51, 102, 0, 255}), test::kUByte, 3, "VEC2", true);
    // COLOR_0 as normalized u8 vec3 (alpha must become 1) ...
    const int col = b.accessor(b.view(std::vector<uint8_t>{255, 0, 0, 0, 51, 0, 0, 0, 0, 0, 255, 0}), test::kUByte,
                               3, "VEC3", true);
    const auto path = b.write(test::testDir(), "norm.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"TEXCOORD_0\":" + std::to_string(uv) +
                                                    ",\"TEXCOORD_1\":" + std::to_string(uv1) +
                                                    ",\"COLOR_0\":" + std::to_string(col) + "}"));
    const Model m = loadGltf(path);
    const Primitive& p = onlyPrimitive(m);
    ASSERT_EQ(p.indices.size(), 3u);
    const Vertex& v1 = p.vertices[p.indices[1]];  // flat shading keeps corner order
    EXPECT_FLOAT_EQ(v1.uv0.x, 32768.0f / 65535.0f);
    EXPECT_FLOAT_EQ(v1.uv0.y, 0.0f);
    EXPECT_FLOAT_EQ(v1.uv1.x, 0.2f);
    EXPECT_FLOAT_EQ(v1.uv1.y, 0.4f);
    EXPECT_FLOAT_EQ(v1.color.g, 0.2f);
    EXPECT_FLOAT_EQ(v1.color.a, 1.0f);  // vec3 colour: alpha 1
    EXPECT_FLOAT_EQ(p.vertices[p.indices[0]].color.r, 1.0f);
    EXPECT_FLOAT_EQ(p.vertices[p.indices[2]].uv0.y, 1.0f);
}

TEST(GltfMesh, NormalizedU16Vec4ColourAndSignedNormals) {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int col = b.accessor(b.view(std::vector<uint16_t>{65535, 0, 0, 13107, 0, 65535, 0, 65535, 0, 0, 65535, 0}),
                               test::kUShort, 3, "VEC4", true);
    // i8 normalized: -128 clamps to -1 (glTF: max(c / 127, -1)).
    const int nrm = b.accessor(b.view(std::vector<int8_t>{0, 0, 127, 0, 0, -128, 0, 127, 0, 0}), test::kByte, 3,
                               "VEC3", true, 0, "");
    const auto path = b.write(test::testDir(), "norm16.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"NORMAL\":" + std::to_string(nrm) +
                                                    ",\"COLOR_0\":" + std::to_string(col) + "}"));
    const Model m = loadGltf(path);
    const Primitive& p = onlyPrimitive(m);
    EXPECT_FLOAT_EQ(p.vertices[0].color.a, 0.2f);
    EXPECT_FLOAT_EQ(p.vertices[1].color.g, 1.0f);
    EXPECT_FLOAT_EQ(p.vertices[0].normal.z, 1.0f);
    EXPECT_FLOAT_EQ(p.vertices[1].normal.z, -1.0f);
    EXPECT_FLOAT_EQ(p.vertices[2].normal.y, 1.0f);
}

TEST(GltfMesh, SparseAccessorOverridesBaseValues) {
    GltfBuilder b;
    const int base = b.view(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    const int sIdx = b.view(std::vector<uint8_t>{1, 3});
    const int sVal = b.view(std::vector<glm::vec3>{{5, 0, 0}, {7, 8, 9}});
    const std::string sparse = "\"sparse\":{\"count\":2,\"indices\":{\"bufferView\":" + std::to_string(sIdx) +
                               ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(sVal) + "}}";
    const int pos = b.accessor(base, test::kFloat, 4, "VEC3", false, 0, sparse);
    const int nrm = b.floats(kUpNormals);
    // A sparse accessor without bufferView: zeros plus substitutions.
    const int uvIdx = b.view(std::vector<uint16_t>{2});
    const int uvVal = b.view(std::vector<glm::vec2>{{0.25f, 0.75f}});
    const int uv = b.accessor(-1, test::kFloat, 4, "VEC2", false, 0,
                              "\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(uvIdx) +
                                  ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(uvVal) + "}}");
    const auto path = b.write(test::testDir(), "sparse.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"NORMAL\":" + std::to_string(nrm) +
                                                    ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"mode\":5"));
    const Model m = loadGltf(path);
    const auto& v = onlyPrimitive(m).vertices;
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(v[1].position, glm::vec3(5, 0, 0));
    EXPECT_EQ(v[2].position, glm::vec3(0, 1, 0));
    EXPECT_EQ(v[3].position, glm::vec3(7, 8, 9));
    EXPECT_EQ(v[2].uv0, glm::vec2(0.25f, 0.75f));
    EXPECT_EQ(v[1].uv0, glm::vec2(0.0f));
    EXPECT_EQ(onlyPrimitive(m).boundsMax, glm::vec3(7, 8, 9));
}

TEST(GltfMesh, SparseIndexBeyondCountIsAnError) {
    GltfBuilder b;
    const int base = b.view(kFourPoints);
    const int sIdx = b.view(std::vector<uint8_t>{4});
    const int sVal = b.view(std::vector<glm::vec3>{{5, 0, 0}});
    const int pos = b.accessor(base, test::kFloat, 4, "VEC3", false, 0,
                               "\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(sIdx) +
                                   ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(sVal) + "}}");
    const auto path = b.write(test::testDir(), "badsparse.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}"));
    EXPECT_THAT(loadError(path), HasSubstr("accessor 0 (POSITION): sparse index 4 >= count 4"));
}

TEST(GltfMesh, InterleavedByteStride) {
    // position (12 bytes) + uv (8 bytes) interleaved with a 20-byte stride.
    struct Interleaved {
        glm::vec3 p;
        glm::vec2 uv;
    };
    static_assert(sizeof(Interleaved) == 20);
    const std::vector<Interleaved> data = {{{0, 0, 0}, {0.1f, 0.2f}}, {{2, 0, 0}, {0.3f, 0.4f}}, {{0, 3, 0}, {0.5f, 0.6f}}};
    GltfBuilder b;
    const int v = b.view(data, sizeof(Interleaved));
    const int pos = b.accessor(v, test::kFloat, 3, "VEC3");
    const int uv = b.accessor(v, test::kFloat, 3, "VEC2", false, 12);
    const int nrm = b.floats(std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
    const auto path = b.write(test::testDir(), "stride.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"NORMAL\":" + std::to_string(nrm) +
                                                    ",\"TEXCOORD_0\":" + std::to_string(uv) + "}"));
    const Model m = loadGltf(path);
    const auto& vs = onlyPrimitive(m).vertices;
    EXPECT_EQ(vs[1].position, glm::vec3(2, 0, 0));
    EXPECT_EQ(vs[2].uv0, glm::vec2(0.5f, 0.6f));
    EXPECT_EQ(onlyPrimitive(m).boundsMin, glm::vec3(0, 0, 0));
    EXPECT_EQ(onlyPrimitive(m).boundsMax, glm::vec3(2, 3, 0));
}

TEST(GltfMesh, MissingNormalsGiveFlatNormals) {
    GltfBuilder b;
    // Two triangles sharing an edge at a right angle: one in the XY plane, one in the XZ plane.
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}});
    const int idx = b.scalars(std::vector<uint16_t>{0, 1, 2, 0, 1, 3}, test::kUShort);
    const auto path = b.write(test::testDir(), "flat.gltf",
                              test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    "},\"indices\":" + std::to_string(idx)));
    const Primitive p = onlyPrimitive(loadGltf(path));
    ASSERT_EQ(p.vertices.size(), 6u);  // corners are no longer shared
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.vertices[p.indices[c]].normal, glm::vec3(0, 0, 1));
    for (int c = 3; c < 6; ++c) EXPECT_EQ(p.vertices[p.indices[c]].normal, glm::vec3(0, 1, 0));
    EXPECT_FALSE(p.hasTangents);  // no material, no normal map
}

}  // namespace
}  // namespace pbr
