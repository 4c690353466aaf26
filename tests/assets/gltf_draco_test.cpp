// KHR_draco_mesh_compression: a quad encoded here with Draco's own encoder loads as the same
// geometry (in .gltf and GLB), and broken Draco primitives are InputErrors naming the element.
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "assets/gltf_loader.h"
#include "core/error.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using test::GltfBuilder;
using ::testing::HasSubstr;

// The quad's two counter-clockwise triangles (seen from +Z); uv = (x, 1 - y).
const std::array<std::array<glm::vec3, 3>, 2> kQuad = {
    {{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}}}};

struct Encoded {
    std::vector<uint8_t> bytes;
    int points = 0, faces = 0;
    int positionId = 0, normalId = 0, uvId = 0;
};

Encoded encodeQuad() {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(2);
    const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    for (int f = 0; f < 2; ++f) {
        const auto& t = kQuad[size_t(f)];
        const glm::vec3 n(0, 0, 1);
        const glm::vec2 uvs[3] = {{t[0].x, 1 - t[0].y}, {t[1].x, 1 - t[1].y}, {t[2].x, 1 - t[2].y}};
        builder.SetAttributeValuesForFace(pos, draco::FaceIndex(f), &t[0], &t[1], &t[2]);
        builder.SetAttributeValuesForFace(nrm, draco::FaceIndex(f), &n, &n, &n);
        builder.SetAttributeValuesForFace(uv, draco::FaceIndex(f), &uvs[0], &uvs[1], &uvs[2]);
    }
    const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;  // no quantization: lossless, so values compare exactly
    draco::EncoderBuffer out;
    EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &out).ok());
    Encoded e;
    e.bytes.assign(out.data(), out.data() + out.size());
    e.points = int(mesh->num_points());
    e.faces = int(mesh->num_faces());
    e.positionId = int(mesh->attribute(pos)->unique_id());
    e.normalId = int(mesh->attribute(nrm)->unique_id());
    e.uvId = int(mesh->attribute(uv)->unique_id());
    return e;
}

struct DracoDoc {
    GltfBuilder builder;
    std::string members;
};

// A document whose one primitive is `e`; `positionCount`/`positionId`/`view` override what a
// correct file holds, to make broken ones.
DracoDoc dracoDocument(const Encoded& e, int positionCount = -1, int positionId = -1,
                       int view = -1) {
    DracoDoc d;
    const int dracoView = d.builder.view(e.bytes.data(), e.bytes.size());
    const size_t points = size_t(e.points);
    const int pos = d.builder.accessor(-1, test::kFloat,
                                       positionCount < 0 ? points : size_t(positionCount), "VEC3");
    const int nrm = d.builder.accessor(-1, test::kFloat, points, "VEC3");
    const int uv = d.builder.accessor(-1, test::kFloat, points, "VEC2");
    const int idx = d.builder.accessor(-1, test::kUShort, size_t(e.faces) * 3, "SCALAR");
    auto n = [](int v) { return std::to_string(v); };
    d.members = test::singlePrimitive(
        "\"attributes\":{\"POSITION\":" + n(pos) + ",\"NORMAL\":" + n(nrm) +
            ",\"TEXCOORD_0\":" + n(uv) + "},\"indices\":" + n(idx) +
            ",\"extensions\":{\"KHR_draco_mesh_compression\":{\"bufferView\":" +
            n(view < 0 ? dracoView : view) +
            ",\"attributes\":{\"POSITION\":" + n(positionId < 0 ? e.positionId : positionId) +
            ",\"NORMAL\":" + n(e.normalId) + ",\"TEXCOORD_0\":" + n(e.uvId) + "}}}",
        "\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],\"extensionsRequired\":[\"KHR_draco_"
        "mesh_compression\"]");
    return d;
}

using test::loadError;

void expectQuad(const Model& m, const Encoded& e) {
    ASSERT_EQ(m.meshes.size(), 1u);
    ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
    const Primitive& p = m.meshes[0].primitives[0];
    EXPECT_EQ(p.vertices.size(), size_t(e.points));
    ASSERT_EQ(p.indices.size(), 6u);
    // The same two triangles (Draco may reorder points and faces, and rotate a triangle's
    // corners, but keeps each triangle's winding).
    std::set<std::array<float, 9>> expected, got;
    auto canonical = [](std::array<glm::vec3, 3> t) {
        while (!(t[0] == *std::min_element(t.begin(), t.end(), [](glm::vec3 a, glm::vec3 b) {
                     return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
                 })))
            std::rotate(t.begin(), t.begin() + 1, t.end());
        return std::array<float, 9>{t[0].x, t[0].y, t[0].z, t[1].x, t[1].y,
                                    t[1].z, t[2].x, t[2].y, t[2].z};
    };
    for (const auto& t : kQuad) expected.insert(canonical(t));
    for (size_t i = 0; i < 6; i += 3)
        got.insert(
            canonical({p.vertices[p.indices[i]].position, p.vertices[p.indices[i + 1]].position,
                       p.vertices[p.indices[i + 2]].position}));
    EXPECT_EQ(got, expected);
    for (const Vertex& v : p.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        EXPECT_EQ(v.uv0,
                  glm::vec2(v.position.x, 1 - v.position.y));  // attributes stay with their point
    }
    EXPECT_EQ(p.boundsMin, glm::vec3(0, 0, 0));
    EXPECT_EQ(p.boundsMax, glm::vec3(1, 1, 0));
}

TEST(GltfDraco, QuadDecodesToTheEncodedGeometry) {
    const Encoded e = encodeQuad();
    ASSERT_EQ(e.faces, 2);
    const DracoDoc d = dracoDocument(e);
    const Model m = loadGltf(d.builder.write(test::testDir(), "quad.gltf", d.members));
    expectQuad(m, e);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(GltfDraco, GlbDecodesToTheEncodedGeometry) {
    const Encoded e = encodeQuad();
    const DracoDoc d = dracoDocument(e);
    expectQuad(loadGltf(test::writeFile(test::testDir(), "quad.glb",
                                        test::glbWithJson(d.builder.json(d.members)))),
               e);
}

TEST(GltfDraco, CorruptDracoDataNamesThePrimitive) {
    Encoded e = encodeQuad();
    for (size_t i = 8; i < e.bytes.size(); ++i)
        e.bytes[i] = uint8_t(i * 37);  // header kept, body garbage
    const DracoDoc d = dracoDocument(e);
    EXPECT_THAT(loadError(d.builder.write(test::testDir(), "corrupt.gltf", d.members)),
                HasSubstr("corrupt.gltf: meshes[0] \"m\" primitives[0]: "
                          "KHR_draco_mesh_compression: bufferView 0 is "
                          "not a decodable Draco mesh"));
}

TEST(GltfDraco, InconsistentPrimitivesNameWhatDisagrees) {
    const Encoded e = encodeQuad();
    const std::string where = "meshes[0] \"m\" primitives[0]: KHR_draco_mesh_compression: ";
    {
        const DracoDoc d = dracoDocument(e, /*positionCount=*/e.points + 1);
        EXPECT_THAT(
            loadError(d.builder.write(test::testDir(), "count.gltf", d.members)),
            HasSubstr(where + "accessor 0 (POSITION): count " + std::to_string(e.points + 1) +
                      " != " + std::to_string(e.points) + " decoded points"));
    }
    {
        const DracoDoc d = dracoDocument(e, -1, /*positionId=*/7);
        EXPECT_THAT(
            loadError(d.builder.write(test::testDir(), "id.gltf", d.members)),
            HasSubstr(where +
                      "attributes.POSITION = 7: the Draco mesh has no attribute with that id"));
    }
    {
        const DracoDoc d = dracoDocument(e, -1, -1, /*view=*/9);
        EXPECT_THAT(loadError(d.builder.write(test::testDir(), "view.gltf", d.members)),
                    HasSubstr(where + "bufferView must be the index of one of the 1 bufferViews"));
    }
}

}  // namespace
}  // namespace pbr
