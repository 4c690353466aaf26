// Skinned draws on the device: a joint matrix with a negative determinant mirrors the triangles
// it moves like a negative-scale node does (the outside stays the outside, culling and
// double-sided shading follow), and weights that do not sum to 1 (or sum to 0) are drawn as the
// loader normalised them. Each skinned render is compared with a rigid model the existing
// negative-scale and rest-pose paths draw: what the skin must reproduce.
#include <gtest/gtest.h>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

// A right triangle in z = 0 facing +Z, left-right asymmetric, flat normals +Z.
const std::vector<glm::vec3> kTriangle = {{-0.3f, -1, 0}, {1, -1, 0}, {1, 1, 0}};

// The triangle drawn by node 0. Skinned (`weights` per vertex on joints 0 and 1 = nodes 1 and 2,
// no inverse bind matrices) when `weights` is not empty; `nodes` gives nodes 1, 2 (and node 0's
// own members before them when rigid, e.g. "\"scale\":[-1,1,1]").
std::filesystem::path writeTriangle(const std::string& name, const std::vector<glm::vec4>& weights,
                                    const std::string& node0, const std::string& jointNodes,
                                    bool doubleSided) {
    GltfBuilder b;
    std::string attributes =
        "\"POSITION\":" + std::to_string(b.floats(kTriangle)) +
        ",\"NORMAL\":" + std::to_string(b.floats(std::vector<glm::vec3>(3, {0, 0, 1})));
    std::string skin;
    if (!weights.empty()) {
        const std::vector<uint8_t> joints = {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
        attributes +=
            ",\"JOINTS_0\":" + std::to_string(b.accessor(b.view(joints), kUByte, 3, "VEC4")) +
            ",\"WEIGHTS_0\":" + std::to_string(b.floats(weights));
        skin = ",\"skin\":0";
    }
    const std::string material =
        std::string("\"materials\":[{\"doubleSided\":") + (doubleSided ? "true" : "false") +
        ",\"pbrMetallicRoughness\":{\"metallicFactor\":0,\"roughnessFactor\":0.6}}]";
    return b.write(testDir(), name,
                   "\"meshes\":[{\"primitives\":[{\"attributes\":{" + attributes +
                       "},\"material\":0}]}]," + material + ",\"nodes\":[{\"mesh\":0" + skin +
                       node0 + "}," + jointNodes + "]" +
                       (weights.empty() ? "" : ",\"skins\":[{\"joints\":[1,2]}]") +
                       ",\"scenes\":[{\"nodes\":[0,1,2]}]");
}

pbr::Scene litScene(const std::filesystem::path& gltf) {
    pbr::Scene scene = darkSphereScene(64);
    scene.models = {gltfModel(gltf)};
    scene.lights = {
        pointLight({0.5f, 0.5f, 1.5f}, 1.0f, 1.5f)};  // close: shading depends on position
    scene.render.ambient = 0.02f;
    return scene;
}

int pixelsDifferingFrom(const pbr::Image& a, const pbr::Image& b, float tol) {
    int n = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i)
        for (int c = 0; c < 4; ++c)
            if (std::abs(a.pixels[i * 4 + c] - b.pixels[i * 4 + c]) > tol) {
                ++n;
                break;
            }
    return n;
}

const std::vector<glm::vec4> kAllOnJoint1(3, glm::vec4(0, 1, 0, 0));

// Joint 1 mirrors x (scale −1, 1, 1): the skinned triangle must look exactly like the rigid one
// under a node of scale (−1, 1, 1): same pixels covered, same shading. Without the per-vertex
// facing the mirrored triangle winds clockwise on screen and a single-sided one is culled.
TEST(SkinFacing, MirroringJointRendersLikeANegativeScaleNode) {
    for (const bool doubleSided : {false, true}) {
        const pbr::Image rigid =
            render(litScene(writeTriangle(doubleSided ? "rigid2.gltf" : "rigid1.gltf", {},
                                          ",\"scale\":[-1,1,1]", "{},{}", doubleSided)));
        const pbr::Image skinned = render(
            litScene(writeTriangle(doubleSided ? "skinned2.gltf" : "skinned1.gltf", kAllOnJoint1,
                                   "", "{},{\"scale\":[-1,1,1]}", doubleSided)));
        ASSERT_GT(coveredPixels(rigid), 400) << "doubleSided " << doubleSided;
        EXPECT_EQ(coveredPixels(skinned), coveredPixels(rigid)) << "doubleSided " << doubleSided;
        EXPECT_LE(pixelsDifferingFrom(skinned, rigid, 1e-3f), 2) << "doubleSided " << doubleSided;
    }
    // Seen from behind, the single-sided mirrored triangle is culled like the rigid mirrored one.
    pbr::Scene behind = litScene(
        writeTriangle("skinned3.gltf", kAllOnJoint1, "", "{},{\"scale\":[-1,1,1]}", false));
    behind.camera.position.z = -4.0f;
    EXPECT_EQ(coveredPixels(render(behind)), 0);
}

// One test (one ~1.3 s device set-up under ctest) for both weight cases, each against the rigid
// triangle. Weights 0.25 + 0.25 on joints at the origin: normalised, the triangle is drawn where
// it is; raw, the position's w would be 0.5: the same pixels, but the shading would see the
// fragment at half its distance from the origin (and from a light 1.5 away). All weights 0 (the
// loader warns): the rest position, not a triangle collapsed to a point.
TEST(SkinWeights, UnnormalisedAndZeroWeightsDrawLikeTheRestPose) {
    const pbr::Image rigid = render(litScene(writeTriangle("rigid.gltf", {}, "", "{},{}", false)));
    ASSERT_GT(coveredPixels(rigid), 400);
    const pbr::Image quarters = render(litScene(writeTriangle(
        "quarters.gltf", std::vector<glm::vec4>(3, {0.25f, 0.25f, 0, 0}), "", "{},{}", false)));
    EXPECT_LE(pixelsDifferingFrom(quarters, rigid, 1e-3f), 2) << "weights 0.25 + 0.25";
    const pbr::Image zeros =
        render(litScene(writeTriangle("zeros.gltf", std::vector<glm::vec4>(3, glm::vec4(0.0f)), "",
                                      "{},{\"translation\":[3,0,0]}", false)));
    EXPECT_LE(pixelsDifferingFrom(zeros, rigid, 1e-3f), 2) << "weights all 0";
}

}  // namespace
