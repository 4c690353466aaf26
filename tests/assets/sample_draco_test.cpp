// The Khronos Draco samples: CesiumMan's glTF-Draco form decodes to the geometry of its plain
// form, and both Draco samples match the bounds their exporter declared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "asset_root.h"
#include "assets/gltf_loader.h"

namespace pbr {
namespace {

std::filesystem::path model(const std::string& relative) {
    return test::assetRoot() / "models" / relative;
}

// Draco quantises CesiumMan's positions to 11 bits over its 1.5 m height: steps of 0.74 mm. A
// decoded position lies within half a step of the original in each axis; 1 mm is allowed.
constexpr float kQuantisationTolerance = 1e-3f;

// Each primitive's decoded counts and bounds agree with the POSITION accessor's count and
// min/max in the file, which the exporter wrote from the data it compressed (read here with
// nlohmann::json, not the loader).
void expectDeclaredBounds(const std::filesystem::path& gltf, const Model& m) {
    std::ifstream in(gltf);
    const nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_EQ(m.meshes.size(), doc["meshes"].size());
    for (size_t i = 0; i < m.meshes.size(); ++i)
        for (size_t p = 0; p < m.meshes[i].primitives.size(); ++p) {
            SCOPED_TRACE("mesh " + std::to_string(i) + " primitive " + std::to_string(p));
            const nlohmann::json& prim = doc["meshes"][i]["primitives"][p];
            const nlohmann::json& pos =
                doc["accessors"][prim["attributes"]["POSITION"].get<size_t>()];
            const Primitive& got = m.meshes[i].primitives[p];
            EXPECT_EQ(got.vertices.size(), pos["count"].get<size_t>());
            EXPECT_EQ(got.indices.size(),
                      doc["accessors"][prim["indices"].get<size_t>()]["count"].get<size_t>());
            // The declared box is the decoded one grown by about one quantisation step (0.05% of
            // the extent in both models): inside it, and within 0.1% of the extent of it.
            const glm::vec3 lo(pos["min"][0], pos["min"][1], pos["min"][2]);
            const glm::vec3 hi(pos["max"][0], pos["max"][1], pos["max"][2]);
            const glm::vec3 extent = hi - lo;
            const float slack = 1e-3f * std::max({extent.x, extent.y, extent.z});
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(got.boundsMin[c], lo[c] - 1e-6f);
                EXPECT_LE(got.boundsMax[c], hi[c] + 1e-6f);
                EXPECT_NEAR(got.boundsMin[c], lo[c], slack);
                EXPECT_NEAR(got.boundsMax[c], hi[c], slack);
            }
        }
}

TEST(SampleDraco, CesiumManDecodesToThePlainGeometry) {
    REQUIRE_ASSETS();
    const Model plain = loadGltf(model("CesiumMan/glTF/CesiumMan.gltf"));
    const Model draco = loadGltf(model("CesiumMan/glTF-Draco/CesiumMan.gltf"));
    expectDeclaredBounds(model("CesiumMan/glTF-Draco/CesiumMan.gltf"), draco);
    ASSERT_EQ(draco.meshes.size(), 1u);
    const Primitive& a = plain.meshes[0].primitives.at(0);
    const Primitive& b = draco.meshes[0].primitives.at(0);
    EXPECT_EQ(b.indices.size(), a.indices.size());  // the same 4672 triangles
    // Draco splits vertices at seams its own way (3572 points for the plain form's 3273), so
    // compare shapes: bounds, and every decoded vertex lies on an original one.
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(b.boundsMin[c], a.boundsMin[c], kQuantisationTolerance);
        EXPECT_NEAR(b.boundsMax[c], a.boundsMax[c], kQuantisationTolerance);
    }
    size_t far = 0;
    for (const Vertex& v : b.vertices) {
        float nearest = INFINITY;
        for (const Vertex& w : a.vertices) {
            const glm::vec3 d = glm::abs(v.position - w.position);
            nearest = std::min(nearest, std::max({d.x, d.y, d.z}));
        }
        far += nearest > kQuantisationTolerance;
    }
    EXPECT_EQ(far, 0u) << "decoded vertices farther than 1 mm from every original vertex";
    EXPECT_EQ(draco.materials.size(), plain.materials.size());
    EXPECT_EQ(draco.instances.size(), plain.instances.size());
}

TEST(SampleDraco, CesiumMilkTruckMatchesItsDeclaredBounds) {
    REQUIRE_ASSETS();
    const auto path = model("CesiumMilkTruck/glTF-Draco/CesiumMilkTruck.gltf");
    const Model m = loadGltf(path);
    expectDeclaredBounds(path, m);
    EXPECT_EQ(m.meshes.size(), 2u);
    EXPECT_EQ(m.instances.size(), 3u);  // the body and two wheel nodes sharing mesh 0
}

}  // namespace
}  // namespace pbr
