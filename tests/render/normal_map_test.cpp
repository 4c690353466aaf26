// Tangent-space normal mapping on both faces of a double-sided surface, checked in the `normal`
// debug view (colour = n·0.5 + 0.5) against normals worked out by hand.
//
// The quad lies in z = 0 facing +Z, TANGENT = +X (w = +1, so B = N × T = +Y), UV u along +X. Its
// normal map is one constant texel t = (0.6, 0, 0.8) (8-bit: 204, 128, 230), so the front's shading
// normal is 0.6·T + 0.8·N = (0.6, 0, 0.8). The back face is the same sheet seen from behind; its
// surface normal there is the negation, −0.6·T − 0.8·N = (−0.6, 0, −0.8): T, B and N all flip
// (as the Khronos Sample Viewer does). Flipping only N and B would mirror the X perturbation and
// give (+0.6, 0, −0.8). Tolerance 0.02 per component: 8-bit quantisation of the texel (±0.004)
// and normalisation.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

std::filesystem::path writeNormalMappedQuad(const std::filesystem::path& dir) {
    const unsigned char texel[2 * 3] = {204, 128, 230, 204, 128, 230};  // t = (0.6, 0.004, 0.8) · ½ + ½
    auto out = OIIO::ImageOutput::create("png");
    EXPECT_TRUE(out && out->open((dir / "normal.png").string(), OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::UINT8)));
    out->write_image(OIIO::TypeDesc::UINT8, texel);
    out->close();

    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    const int nrm = b.floats(std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    const int tan = b.floats(std::vector<glm::vec4>(4, glm::vec4(1, 0, 0, 1)));
    const int uv = b.floats(std::vector<glm::vec2>{{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    const int idx = b.scalars(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    return b.write(dir, "normal_quad.gltf",
                   singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" +
                                       std::to_string(nrm) + ",\"TANGENT\":" + std::to_string(tan) +
                                       ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"indices\":" +
                                       std::to_string(idx) + ",\"material\":0",
                                   "\"materials\":[{\"doubleSided\":true,\"normalTexture\":{\"index\":0}}],"
                                   "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"normal.png\"}]"));
}

glm::vec3 shadingNormalSeenFrom(float cameraZ) {
    pbr::Scene scene = darkSphereScene();
    scene.models = {gltfModel(writeNormalMappedQuad(testDir()))};
    scene.camera.position = {0.0f, 0.0f, cameraZ};
    scene.render.view = pbr::DebugView::Normal;
    const glm::vec4 c = centrePixel(render(scene));
    EXPECT_EQ(c.a, 1.0f) << "the quad must cover the centre pixel";
    return glm::vec3(c) * 2.0f - 1.0f;
}

TEST(NormalMap, FrontFaceTiltsTowardTheTangent) {
    const glm::vec3 n = shadingNormalSeenFrom(4.0f);
    EXPECT_NEAR(n.x, 0.6f, 0.02f);
    EXPECT_NEAR(n.y, 0.0f, 0.02f);
    EXPECT_NEAR(n.z, 0.8f, 0.02f);
}

TEST(NormalMap, BackFaceOfDoubleSidedSurfaceFlipsTangentBitangentAndNormal) {
    const glm::vec3 n = shadingNormalSeenFrom(-4.0f);
    EXPECT_NEAR(n.x, -0.6f, 0.02f) << "the X perturbation is mirrored: the tangent was not flipped";
    EXPECT_NEAR(n.y, 0.0f, 0.02f);
    EXPECT_NEAR(n.z, -0.8f, 0.02f);
}

}  // namespace
