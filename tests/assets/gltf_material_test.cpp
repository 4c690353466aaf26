// Materials, textures, samplers, images and extension handling.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/gltf_loader.h"
#include "core/error.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// A triangle (with TEXCOORD_0 and TEXCOORD_1) using material 0 when `materials` is non-empty.
std::filesystem::path texturedTriangle(const std::string& name, const std::string& materialMembers,
                                       const std::string& more = "") {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int nrm = b.floats(std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
    const int uv = b.floats(std::vector<glm::vec2>{{0, 1}, {1, 1}, {0, 0}});
    const std::string attrs = "\"attributes\":{\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" +
                              std::to_string(nrm) + ",\"TEXCOORD_0\":" + std::to_string(uv) +
                              ",\"TEXCOORD_1\":" + std::to_string(uv) + "}";
    std::string members = test::singlePrimitive(attrs + (materialMembers.empty() ? "" : ",\"material\":0"), more);
    if (!materialMembers.empty()) members += ",\"materials\":[{" + materialMembers + "}]";
    return b.write(test::testDir(), name, members);
}

const std::string kOneImage =
    std::string("\"images\":[{\"uri\":\"data:image/png;base64,") + test::kPngRgb2x1Base64 +
    "\"}],\"samplers\":[{\"magFilter\":9728,\"minFilter\":9986,\"wrapS\":33071,\"wrapT\":33648},{}],"
    "\"textures\":[{\"source\":0,\"sampler\":0},{\"source\":0}]";

using test::loadError;

TEST(GltfMaterial, NoMaterialMeansIndexMinusOne) {
    const Model m = loadGltf(texturedTriangle("nomat.gltf", ""));
    EXPECT_EQ(m.meshes[0].primitives[0].material, -1);
    EXPECT_TRUE(m.materials.empty());
}

TEST(GltfMaterial, FactorsAndFlags) {
    const Model m = loadGltf(texturedTriangle(
        "factors.gltf",
        "\"name\":\"gold\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0.8,0.2,0.5],\"metallicFactor\":0.9,"
        "\"roughnessFactor\":0.3},\"emissiveFactor\":[0.1,0.2,0.3],\"alphaMode\":\"MASK\",\"alphaCutoff\":0.25,"
        "\"doubleSided\":true,\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":7}}",
        "\"extensionsUsed\":[\"KHR_materials_emissive_strength\"]"));
    ASSERT_EQ(m.materials.size(), 1u);
    const Material& mat = m.materials[0];
    EXPECT_EQ(m.meshes[0].primitives[0].material, 0);
    EXPECT_EQ(mat.name, "gold");
    EXPECT_EQ(mat.baseColorFactor, glm::vec4(1, 0.8f, 0.2f, 0.5f));
    EXPECT_FLOAT_EQ(mat.metallicFactor, 0.9f);
    EXPECT_FLOAT_EQ(mat.roughnessFactor, 0.3f);
    EXPECT_EQ(mat.emissiveFactor, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(mat.emissiveStrength, 7.0f);
    EXPECT_EQ(mat.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(mat.alphaCutoff, 0.25f);
    EXPECT_TRUE(mat.doubleSided);
    EXPECT_FALSE(mat.baseColor.present());
    EXPECT_TRUE(m.warnings.empty());
}

TEST(GltfMaterial, TexturesSamplersAndImages) {
    const Model m = loadGltf(texturedTriangle(
        "tex.gltf",
        "\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},\"metallicRoughnessTexture\":{\"index\":1,"
        "\"texCoord\":1}},\"normalTexture\":{\"index\":1,\"scale\":0.5},\"occlusionTexture\":{\"index\":0,"
        "\"strength\":0.75},\"emissiveTexture\":{\"index\":1}",
        kOneImage));
    const Material& mat = m.materials.at(0);
    ASSERT_EQ(m.images.size(), 1u);  // one image shared by every slot
    EXPECT_EQ(m.images[0].width, 2);
    EXPECT_EQ(m.images[0].height, 1);
    EXPECT_EQ(m.images[0].rgba, (std::vector<uint8_t>{255, 0, 0, 255, 10, 20, 30, 255}));
    EXPECT_EQ(mat.baseColor.image, 0);
    EXPECT_EQ(mat.baseColor.sampler, 0);
    EXPECT_EQ(mat.metallicRoughness.sampler, -1);
    EXPECT_EQ(mat.metallicRoughness.texCoord, 1);
    EXPECT_FLOAT_EQ(mat.normalScale, 0.5f);
    EXPECT_FLOAT_EQ(mat.occlusionStrength, 0.75f);
    EXPECT_TRUE(mat.emissive.present());
    ASSERT_EQ(m.samplers.size(), 2u);
    EXPECT_EQ(m.samplers[0].magFilter, Filter::Nearest);
    EXPECT_EQ(m.samplers[0].minFilter, Filter::Nearest);
    EXPECT_TRUE(m.samplers[0].mipmaps);
    EXPECT_EQ(m.samplers[0].mipFilter, Filter::Linear);
    EXPECT_EQ(m.samplers[0].wrapS, Wrap::ClampToEdge);
    EXPECT_EQ(m.samplers[0].wrapT, Wrap::MirroredRepeat);
    EXPECT_EQ(m.samplers[1].wrapS, Wrap::Repeat);
    EXPECT_EQ(m.samplers[1].minFilter, Filter::Linear);
    // A normal map without TANGENT: tangents are generated.
    EXPECT_TRUE(m.meshes[0].primitives[0].hasTangents);
}

TEST(GltfMaterial, SixteenBitGreyImageBecomesRgba8) {
    const std::string images = std::string("\"images\":[{\"uri\":\"data:image/png;base64,") +
                               test::kPngGrey16Base64 + "\"}],\"textures\":[{\"source\":0}]";
    const Model m = loadGltf(
        texturedTriangle("grey16.gltf", "\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}", images));
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].rgba, (std::vector<uint8_t>{255, 255, 255, 255, 128, 128, 128, 255}));
}

TEST(GltfMaterial, ExternalImageFileAndMissingImage) {
    const auto dir = test::testDir();
    const std::vector<uint8_t> png = test::unbase64(test::kPngRgb2x1Base64);
    test::writeFile(dir, "tex file.png", std::string(png.begin(), png.end()));
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    auto doc = [&](const std::string& uri) {
        return test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "},\"material\":0",
                                     "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],"
                                     "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"" + uri + "\"}]");
    };
    const Model m = loadGltf(b.write(dir, "ext.gltf", doc("tex%20file.png")));
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].rgba[4], 10);
    EXPECT_THAT(loadError(b.write(dir, "missing.gltf", doc("nope.png"))), HasSubstr("images[0] (nope.png)"));
}

TEST(GltfMaterial, TextureTransformIsParsed) {
    const Model m = loadGltf(texturedTriangle(
        "tt.gltf",
        "\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":"
        "{\"offset\":[0.5,-0.25],\"rotation\":1.5707963,\"scale\":[2,3],\"texCoord\":1}}}},"
        "\"emissiveTexture\":{\"index\":0,\"texCoord\":1,\"extensions\":{\"KHR_texture_transform\":{\"scale\":[4,4]}}}",
        kOneImage + ",\"extensionsUsed\":[\"KHR_texture_transform\"]"));
    const TextureSlot& base = m.materials.at(0).baseColor;
    EXPECT_EQ(base.transform.offset, glm::vec2(0.5f, -0.25f));
    EXPECT_FLOAT_EQ(base.transform.rotation, 1.5707963f);
    EXPECT_EQ(base.transform.scale, glm::vec2(2, 3));
    ASSERT_TRUE(base.transform.texCoord.has_value());
    EXPECT_EQ(*base.transform.texCoord, 1);
    EXPECT_EQ(base.texCoord, 1);  // the extension's override wins
    const glm::vec3 uv = base.transform.matrix() * glm::vec3(1, 0, 1);  // scale → (2,0), rotate → (0,-2)
    EXPECT_NEAR(uv.x, 0.5f, 1e-5f);
    EXPECT_NEAR(uv.y, -2.25f, 1e-5f);
    const TextureSlot& emissive = m.materials.at(0).emissive;
    EXPECT_EQ(emissive.transform.scale, glm::vec2(4, 4));
    EXPECT_FALSE(emissive.transform.texCoord.has_value());
    EXPECT_EQ(emissive.texCoord, 1);
    EXPECT_TRUE(m.warnings.empty());
}

TEST(GltfMaterial, RequiredUnsupportedExtensionIsAnError) {
    const auto path = texturedTriangle("req.gltf", "",
                                       "\"extensionsUsed\":[\"EXT_example_compression\",\"KHR_texture_transform\"],"
                                       "\"extensionsRequired\":[\"EXT_example_compression\"]");
    EXPECT_THAT(loadError(path), HasSubstr("req.gltf: requires unsupported extension EXT_example_compression"));
    // Required but supported is fine.
    const auto ok = texturedTriangle("reqok.gltf", "",
                                     "\"extensionsUsed\":[\"KHR_texture_transform\"],"
                                     "\"extensionsRequired\":[\"KHR_texture_transform\"]");
    EXPECT_NO_THROW(loadGltf(ok));
}

// An extension's data can make tinygltf reject the file while parsing (here an indices accessor
// without a bufferView, as a compression extension would have); the error must still name the
// extension (in .gltf and in a GLB's JSON chunk), not the symptom.
TEST(GltfMaterial, RequiredExtensionIsNamedWhenTinygltfRejectsItsData) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int indices = b.accessor(-1, test::kUShort, 3, "SCALAR");
    const std::string members =
        test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + "},\"indices\":" +
                                  std::to_string(indices),
                              "\"extensionsUsed\":[\"EXT_example_compression\"],"
                              "\"extensionsRequired\":[\"EXT_example_compression\"]");
    const auto gltf = b.write(test::testDir(), "compressed.gltf", members);
    EXPECT_THAT(loadError(gltf), HasSubstr("compressed.gltf: requires unsupported extension EXT_example_compression"));

    const auto glbPath = test::writeFile(test::testDir(), "compressed.glb", test::glbWithJson(b.json(members)));
    EXPECT_THAT(loadError(glbPath), HasSubstr("compressed.glb: requires unsupported extension EXT_example_compression"));

    // Without the extension the same document is a plain parse error.
    const auto plain = b.write(test::testDir(), "plain.gltf", test::singlePrimitive(
        "\"attributes\":{\"POSITION\":" + std::to_string(pos) + "},\"indices\":" + std::to_string(indices)));
    EXPECT_THAT(loadError(plain), HasSubstr("invalid bufferView"));
}

TEST(GltfMaterial, UsedUnsupportedExtensionsGiveOneWarning) {
    const Model m = loadGltf(texturedTriangle(
        "used.gltf", "",
        "\"extensionsUsed\":[\"KHR_materials_pbrSpecularGlossiness\",\"KHR_lights_punctual\",\"EXT_foo\"]"));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(m.warnings[0], HasSubstr("ignoring unsupported extensions KHR_materials_pbrSpecularGlossiness, EXT_foo"));
    EXPECT_THAT(m.warnings[0], ::testing::Not(HasSubstr("KHR_lights_punctual")));
}

TEST(GltfMaterial, BadMaterialAndTextureIndicesAreErrors) {
    EXPECT_THAT(loadError(texturedTriangle("badtex.gltf", "\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":5}}",
                                           kOneImage)),
                HasSubstr("materials[0] baseColorTexture: texture 5 out of range (2 textures)"));
    EXPECT_THAT(loadError(texturedTriangle("badmode.gltf", "\"alphaMode\":\"SOMETIMES\"")),
                HasSubstr("unknown alphaMode \"SOMETIMES\""));
}

}  // namespace
}  // namespace pbr
