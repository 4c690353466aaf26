// EXT_meshopt_compression: the gltfpack-made files of tests/data/meshopt (README there) decode to
// exactly the geometry of the same gltfpack run without compression (meshopt is lossless), in
// .gltf and .glb; broken meshopt bufferViews are InputErrors naming the bufferView.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "assets/gltf_loader.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kData =
    std::filesystem::path(PBR_SOURCE_DIR) / "tests" / "data" / "meshopt";

std::vector<uint32_t> rotatedToLowestFirst(std::vector<uint32_t> indices) {
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        while (indices[t] > indices[t + 1] || indices[t] > indices[t + 2])
            std::rotate(indices.begin() + long(t), indices.begin() + long(t) + 1,
                        indices.begin() + long(t) + 3);
    return indices;
}

void expectSameGeometry(const Model& expected, const Model& got) {
    ASSERT_EQ(got.meshes.size(), expected.meshes.size());
    for (size_t m = 0; m < got.meshes.size(); ++m) {
        ASSERT_EQ(got.meshes[m].primitives.size(), expected.meshes[m].primitives.size());
        for (size_t p = 0; p < got.meshes[m].primitives.size(); ++p) {
            const Primitive& a = expected.meshes[m].primitives[p];
            const Primitive& b = got.meshes[m].primitives[p];
            // meshopt's index codec may rotate a triangle's corners (keeping its winding).
            EXPECT_EQ(rotatedToLowestFirst(b.indices), rotatedToLowestFirst(a.indices));
            ASSERT_EQ(b.vertices.size(), a.vertices.size());
            size_t differing = 0;
            for (size_t i = 0; i < a.vertices.size(); ++i)
                differing += a.vertices[i].position != b.vertices[i].position ||
                             a.vertices[i].normal != b.vertices[i].normal ||
                             a.vertices[i].uv0 != b.vertices[i].uv0;
            EXPECT_EQ(differing, 0u);
            EXPECT_EQ(b.boundsMin, a.boundsMin);
            EXPECT_EQ(b.boundsMax, a.boundsMax);
        }
    }
    EXPECT_EQ(got.instances.size(), expected.instances.size());
}

TEST(GltfMeshopt, DecodesToTheUncompressedGeometry) {
    const Model plain = loadGltf(kData / "suzanne-quantized.gltf");
    ASSERT_EQ(plain.triangleCount(), 1132u);  // gltfpack -si 0.1 of Suzanne's 3936 triangles
    for (const char* form : {"suzanne-meshopt.gltf", "suzanne-meshopt.glb"}) {
        SCOPED_TRACE(form);
        const Model m = loadGltf(kData / form);
        expectSameGeometry(plain, m);
        EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    }
}

// suzanne-meshopt.gltf with `edit` applied to its JSON, written beside a copy of its .bin.
std::filesystem::path edited(const std::string& name,
                             const std::function<void(nlohmann::json&)>& edit) {
    std::ifstream in(kData / "suzanne-meshopt.gltf");
    nlohmann::json doc = nlohmann::json::parse(in);
    edit(doc);
    const auto dir = test::testDir();
    std::filesystem::copy_file(kData / "suzanne-meshopt.bin", dir / "suzanne-meshopt.bin");
    return test::writeFile(dir, name, doc.dump());
}

TEST(GltfMeshopt, BrokenBufferViewsNameTheBufferView) {
    const std::string where = "bufferViews[2]: EXT_meshopt_compression: ";
    auto ext = [](nlohmann::json& doc) -> nlohmann::json& {
        return doc["bufferViews"][2]["extensions"]["EXT_meshopt_compression"];
    };
    EXPECT_THAT(test::loadError(
                    edited("corrupt.gltf", [&](nlohmann::json& d) { ext(d)["byteLength"] = 20; })),
                HasSubstr("corrupt.gltf: " + where +
                          "the 20 bytes at offset 4700 of buffer 0 do not decode as TRIANGLES"));
    EXPECT_THAT(test::loadError(
                    edited("beyond.gltf", [&](nlohmann::json& d) { ext(d)["byteOffset"] = 6000; })),
                HasSubstr(where + "1371 bytes at offset 6000 exceed buffer 0 of 6072 bytes"));
    EXPECT_THAT(
        test::loadError(edited("count.gltf", [&](nlohmann::json& d) { ext(d)["count"] = 3397; })),
        HasSubstr(where + "count 3397: TRIANGLES need a multiple of 3"));
    EXPECT_THAT(
        test::loadError(edited("mode.gltf", [&](nlohmann::json& d) { ext(d)["mode"] = "POINTS"; })),
        HasSubstr(where + "mode 'POINTS': expected ATTRIBUTES, TRIANGLES or INDICES"));
    EXPECT_THAT(
        test::loadError(edited("big.gltf", [&](nlohmann::json& d) { ext(d)["count"] = 6000; })),
        HasSubstr(where + "6000 elements of 2 bytes do not fit the bufferView"));
}

}  // namespace
}  // namespace pbr
