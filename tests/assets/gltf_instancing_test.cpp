// EXT_mesh_gpu_instancing: one MeshInstance per instance, world = node world · T·R·S of the
// instance (expected matrices built here with GLM's translate/rotate/scale); bad per-instance
// accessors are InputErrors naming the node and the attribute; SimpleInstancing's 125 cubes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

struct InstancingDoc {
    test::GltfBuilder b;
    int translation = -1, rotation = -1, scale = -1;
};

// Two instances: T (1,0,0) and (0,5,0); R identity and 90° about Z (as normalized SHORTs); S 2.
InstancingDoc twoInstances() {
    InstancingDoc d;
    d.translation = d.b.floats(std::vector<glm::vec3>{{1, 0, 0}, {0, 5, 0}});
    const std::vector<int16_t> q = {0, 0, 0, 32767, 0, 0, 23170, 23170};  // 23170/32767 = 0.70711
    d.rotation = d.b.accessor(d.b.view(q), test::kShort, 2, "VEC4", true);
    d.scale = d.b.floats(std::vector<glm::vec3>{{2, 2, 2}, {2, 2, 2}});
    return d;
}

std::filesystem::path write(InstancingDoc& d, const std::string& name,
                            const std::string& attributes) {
    const int pos = d.b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    return d.b.write(
        test::testDir(), name,
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
            "}}]}],\"nodes\":[{\"name\":\"many\",\"mesh\":0,\"translation\":[0,0,3],\"extensions\":"
            "{\"EXT_mesh_gpu_instancing\":{\"attributes\":{" +
            attributes +
            "}}}}],\"scenes\":[{\"nodes\":[0]}],\"extensionsUsed\":[\"EXT_mesh_gpu_instancing\"]");
}

std::string all(const InstancingDoc& d) {
    return "\"TRANSLATION\":" + std::to_string(d.translation) +
           ",\"ROTATION\":" + std::to_string(d.rotation) + ",\"SCALE\":" + std::to_string(d.scale);
}

void expectNear(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(a[c][r], b[c][r], 1e-4f) << "column " << c << " row " << r;
}

TEST(GltfInstancing, EachInstanceIsTheNodeTimesItsTrs) {
    InstancingDoc d = twoInstances();
    const Model m = loadGltf(write(d, "two.gltf", all(d)));
    ASSERT_EQ(m.instances.size(), 2u);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    const glm::mat4 node = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 3));
    const glm::mat4 first = glm::scale(glm::translate(node, glm::vec3(1, 0, 0)), glm::vec3(2.0f));
    glm::mat4 second = glm::translate(node, glm::vec3(0, 5, 0));
    second =
        glm::scale(glm::rotate(second, glm::radians(90.0f), glm::vec3(0, 0, 1)), glm::vec3(2.0f));
    expectNear(m.instances[0].world, first);
    expectNear(m.instances[1].world, second);
    for (const MeshInstance& inst : m.instances) {
        EXPECT_EQ(inst.node, 0);
        EXPECT_EQ(inst.mesh, 0);
        expectNear(node * inst.local, inst.world);  // what an animated node re-poses with
    }
}

TEST(GltfInstancing, BadPerInstanceAccessorsNameTheNodeAndAttribute) {
    const std::string where = "nodes[0] \"many\": EXT_mesh_gpu_instancing: ";
    {
        InstancingDoc d = twoInstances();
        const int three = d.b.floats(std::vector<glm::vec3>{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
        const std::string attrs = "\"TRANSLATION\":" + std::to_string(d.translation) +
                                  ",\"SCALE\":" + std::to_string(three);
        EXPECT_THAT(test::loadError(write(d, "count.gltf", attrs)),
                    HasSubstr(where + "accessor " + std::to_string(three) +
                              " (SCALE): count 3 != TRANSLATION count 2"));
    }
    {
        InstancingDoc d = twoInstances();
        EXPECT_THAT(
            test::loadError(write(d, "type.gltf", "\"ROTATION\":" + std::to_string(d.translation))),
            HasSubstr(where + "accessor " + std::to_string(d.translation) + " (ROTATION)"));
    }
    {
        InstancingDoc d = twoInstances();
        const int bytes = d.b.accessor(d.b.view(std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 0, 0}),
                                       test::kUByte, 2, "VEC3");
        EXPECT_THAT(
            test::loadError(write(d, "component.gltf", "\"TRANSLATION\":" + std::to_string(bytes))),
            HasSubstr(where + "accessor " + std::to_string(bytes) +
                      " (TRANSLATION): component type 5121, expected FLOAT"));
    }
    {
        InstancingDoc d = twoInstances();
        EXPECT_THAT(test::loadError(write(d, "range.gltf", "\"SCALE\":99")),
                    HasSubstr(where + "accessor 99 (SCALE)"));
    }
}

TEST(GltfInstancing, SimpleInstancingPlacesItsCubeGrid) {
    REQUIRE_ASSETS();
    const Model m =
        loadGltf(test::assetRoot() / "models/SimpleInstancing/glTF/SimpleInstancing.gltf");
    ASSERT_EQ(m.instances.size(), 125u);  // the TRANSLATION accessor's count: a 5×5×5 grid
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const MeshInstance& inst : m.instances) {
        lo = glm::min(lo, glm::vec3(inst.world[3]));
        hi = glm::max(hi, glm::vec3(inst.world[3]));
    }
    EXPECT_EQ(lo, glm::vec3(0.0f));  // the accessor's min and max
    EXPECT_EQ(hi, glm::vec3(10.0f));
}

}  // namespace
}  // namespace pbr
