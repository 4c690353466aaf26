// KHR_materials_unlit, _ior, _specular, _clearcoat, _sheen, _transmission, _volume and _iridescence →
// pbr::Material: values, texture slots, defaults, and schema violations as errors that name the
// material, extension and property.
#include <gmock/gmock.h>
#include <cmath>
#include <gtest/gtest.h>

#include "assets/gltf_loader.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;
using test::loadError;

const std::string kExtensions =
    "\"extensionsUsed\":[\"KHR_materials_unlit\",\"KHR_materials_ior\",\"KHR_materials_specular\","
    "\"KHR_materials_clearcoat\",\"KHR_materials_sheen\",\"KHR_materials_transmission\",\"KHR_materials_volume\"]";

// Two textures of one 2x1 PNG, then a triangle whose material 0 has `extensions` (JSON members).
std::filesystem::path layeredTriangle(const std::string& name, const std::string& extensions,
                                      const std::string& more = kExtensions) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = b.floats(std::vector<glm::vec2>{{0, 1}, {1, 1}, {0, 0}});
    std::string members = test::singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                                    ",\"TEXCOORD_0\":" + std::to_string(uv) +
                                                    ",\"TEXCOORD_1\":" + std::to_string(uv) + "},\"material\":0",
                                                more);
    members += ",\"materials\":[{\"name\":\"paint\",\"extensions\":{" + extensions + "}}]";
    members += std::string(",\"images\":[{\"uri\":\"data:image/png;base64,") + test::kPngRgb2x1Base64 +
               "\"}],\"textures\":[{\"source\":0},{\"source\":0}]";
    return b.write(test::testDir(), name, members);
}

TEST(GltfMaterialExtensions, DefaultsLeaveTheCoreMaterial) {
    const Material m;
    EXPECT_FALSE(m.unlit);
    EXPECT_FLOAT_EQ(m.ior, 1.5f);
    EXPECT_FLOAT_EQ(m.specular.factor, 1.0f);
    EXPECT_EQ(m.specular.colorFactor, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(m.clearcoat.factor, 0.0f);
    EXPECT_EQ(m.sheen.colorFactor, glm::vec3(0.0f));
    // An extension object without properties takes the extension's defaults.
    const Model model = loadGltf(layeredTriangle("empty.gltf", "\"KHR_materials_clearcoat\":{},\"KHR_materials_sheen\":{}"));
    EXPECT_FLOAT_EQ(model.materials[0].clearcoat.factor, 0.0f);
    EXPECT_FLOAT_EQ(model.materials[0].clearcoat.normalScale, 1.0f);
    EXPECT_EQ(model.materials[0].sheen.colorFactor, glm::vec3(0.0f));
}

TEST(GltfMaterialExtensions, ValuesAndTexturesAreRead) {
    const Model model = loadGltf(layeredTriangle(
        "layers.gltf",
        "\"KHR_materials_ior\":{\"ior\":1.33},"
        "\"KHR_materials_specular\":{\"specularFactor\":0.4,\"specularTexture\":{\"index\":1},"
        "\"specularColorFactor\":[2,1,0.5],\"specularColorTexture\":{\"index\":0,\"texCoord\":1}},"
        "\"KHR_materials_clearcoat\":{\"clearcoatFactor\":0.9,\"clearcoatTexture\":{\"index\":0},"
        "\"clearcoatRoughnessFactor\":0.2,\"clearcoatRoughnessTexture\":{\"index\":1},"
        "\"clearcoatNormalTexture\":{\"index\":1,\"scale\":0.5}},"
        "\"KHR_materials_sheen\":{\"sheenColorFactor\":[0.1,0.2,0.3],\"sheenColorTexture\":{\"index\":0},"
        "\"sheenRoughnessFactor\":0.7,\"sheenRoughnessTexture\":{\"index\":1,\"extensions\":"
        "{\"KHR_texture_transform\":{\"scale\":[2,2]}}}}",
        kExtensions.substr(0, kExtensions.size() - 1) + ",\"KHR_texture_transform\"]"));
    ASSERT_EQ(model.materials.size(), 1u);
    const Material& m = model.materials[0];
    EXPECT_FLOAT_EQ(m.ior, 1.33f);
    EXPECT_FLOAT_EQ(m.specular.factor, 0.4f);
    EXPECT_EQ(m.specular.colorFactor, glm::vec3(2.0f, 1.0f, 0.5f));
    EXPECT_TRUE(m.specular.texture.present());
    EXPECT_EQ(m.specular.colorTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.clearcoat.factor, 0.9f);
    EXPECT_FLOAT_EQ(m.clearcoat.roughnessFactor, 0.2f);
    EXPECT_FLOAT_EQ(m.clearcoat.normalScale, 0.5f);
    EXPECT_TRUE(m.clearcoat.texture.present() && m.clearcoat.roughnessTexture.present() &&
                m.clearcoat.normalTexture.present());
    EXPECT_EQ(m.sheen.colorFactor, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(m.sheen.roughnessFactor, 0.7f);
    EXPECT_TRUE(m.sheen.colorTexture.present());
    EXPECT_EQ(m.sheen.roughnessTexture.transform.scale, glm::vec2(2.0f));
    EXPECT_FALSE(m.unlit);
    EXPECT_EQ(model.images.size(), 1u);  // one image, however many slots use it
    EXPECT_TRUE(model.warnings.empty()) << model.warnings[0];
}

TEST(GltfMaterialExtensions, UnlitIsReadAndRequiredUnlitLoads) {
    const Model model = loadGltf(layeredTriangle(
        "unlit.gltf", "\"KHR_materials_unlit\":{}",
        "\"extensionsUsed\":[\"KHR_materials_unlit\"],\"extensionsRequired\":[\"KHR_materials_unlit\"]"));
    EXPECT_TRUE(model.materials[0].unlit);
}

TEST(GltfMaterialExtensions, IorZeroIsTheSchemasMirror) {
    EXPECT_FLOAT_EQ(loadGltf(layeredTriangle("ior0.gltf", "\"KHR_materials_ior\":{\"ior\":0}")).materials[0].ior, 0.0f);
}

TEST(GltfMaterialExtensions, TransmissionAndVolumeAreRead) {
    const Model plain = loadGltf(layeredTriangle("opaque.gltf", "\"KHR_materials_volume\":{}"));
    EXPECT_FALSE(plain.materials[0].transmissive());
    EXPECT_EQ(plain.materials[0].volume.thicknessFactor, 0.0f);
    EXPECT_TRUE(std::isinf(plain.materials[0].volume.attenuationDistance));  // the schema's default: clear
    EXPECT_EQ(plain.materials[0].volume.attenuationColor, glm::vec3(1.0f));
    const Model model = loadGltf(layeredTriangle(
        "glass.gltf",
        "\"KHR_materials_transmission\":{\"transmissionFactor\":0.8,\"transmissionTexture\":{\"index\":0}},"
        "\"KHR_materials_volume\":{\"thicknessFactor\":0.25,\"thicknessTexture\":{\"index\":1,\"texCoord\":1},"
        "\"attenuationDistance\":0.5,\"attenuationColor\":[0.1,0.5,0.9]}"));
    const Material& m = model.materials[0];
    EXPECT_TRUE(m.transmissive());
    EXPECT_FLOAT_EQ(m.transmission.factor, 0.8f);
    EXPECT_TRUE(m.transmission.texture.present());
    EXPECT_FLOAT_EQ(m.volume.thicknessFactor, 0.25f);
    EXPECT_TRUE(m.volume.thicknessTexture.present());
    EXPECT_EQ(m.volume.thicknessTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.volume.attenuationDistance, 0.5f);
    EXPECT_EQ(m.volume.attenuationColor, glm::vec3(0.1f, 0.5f, 0.9f));
    EXPECT_TRUE(model.warnings.empty()) << model.warnings[0];
}

TEST(GltfMaterialExtensions, ValuesOutsideTheSchemaAreErrors) {
    EXPECT_THAT(loadError(layeredTriangle("cc.gltf", "\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1.5}")),
                HasSubstr("cc.gltf: materials[0] \"paint\": KHR_materials_clearcoat: clearcoatFactor is 1.5; "
                          "expected a number in [0, 1]"));
    EXPECT_THAT(loadError(layeredTriangle("ior.gltf", "\"KHR_materials_ior\":{\"ior\":0.5}")),
                HasSubstr("KHR_materials_ior: ior is 0.5; expected 0 or at least 1"));
    EXPECT_THAT(loadError(layeredTriangle("sheen.gltf", "\"KHR_materials_sheen\":{\"sheenColorFactor\":[1,2,0]}")),
                HasSubstr("KHR_materials_sheen: sheenColorFactor must hold 3 numbers in [0, 1]"));
    EXPECT_THAT(loadError(layeredTriangle("spec.gltf", "\"KHR_materials_specular\":{\"specularFactor\":\"high\"}")),
                HasSubstr("KHR_materials_specular: specularFactor must be a number"));
    EXPECT_THAT(loadError(layeredTriangle("tex.gltf", "\"KHR_materials_sheen\":{\"sheenColorTexture\":{\"index\":9}}")),
                HasSubstr("materials[0] \"paint\": KHR_materials_sheen sheenColorTexture: texture 9 out of range (2 textures)"));
    EXPECT_THAT(loadError(layeredTriangle("notex.gltf", "\"KHR_materials_clearcoat\":{\"clearcoatTexture\":{\"texCoord\":1}}")),
                HasSubstr("KHR_materials_clearcoat clearcoatTexture: a texture reference needs an integer \"index\""));
    EXPECT_THAT(loadError(layeredTriangle("tr.gltf", "\"KHR_materials_transmission\":{\"transmissionFactor\":-0.1}")),
                HasSubstr("KHR_materials_transmission: transmissionFactor is -0.1; expected a number in [0, 1]"));
    EXPECT_THAT(loadError(layeredTriangle("vol.gltf", "\"KHR_materials_volume\":{\"attenuationDistance\":0}")),
                HasSubstr("vol.gltf: materials[0] \"paint\": KHR_materials_volume: attenuationDistance is 0; expected a number > 0"));
    EXPECT_THAT(loadError(layeredTriangle("thick.gltf", "\"KHR_materials_volume\":{\"thicknessFactor\":-1}")),
                HasSubstr("KHR_materials_volume: thicknessFactor is -1; expected a number in [0, inf]"));
    EXPECT_THAT(loadError(layeredTriangle("att.gltf", "\"KHR_materials_volume\":{\"attenuationColor\":[1,1]}")),
                HasSubstr("KHR_materials_volume: attenuationColor must be an array of 3 numbers"));
}

TEST(GltfMaterialExtensions, IridescenceReadsItsFactorsTexturesAndDefaults) {
    const Material defaults =
        loadGltf(layeredTriangle("iri0.gltf", "\"KHR_materials_iridescence\":{}")).materials[0];
    EXPECT_FLOAT_EQ(defaults.iridescence.factor, 0.0f);  // the schema's defaults
    EXPECT_FLOAT_EQ(defaults.iridescence.ior, 1.3f);
    EXPECT_FLOAT_EQ(defaults.iridescence.thicknessMinimum, 100.0f);
    EXPECT_FLOAT_EQ(defaults.iridescence.thicknessMaximum, 400.0f);
    EXPECT_FALSE(defaults.iridescence.texture.present() ||
                 defaults.iridescence.thicknessTexture.present());
    const Material m =
        loadGltf(layeredTriangle("iri.gltf",
                                 "\"KHR_materials_iridescence\":{\"iridescenceFactor\":0.8,"
                                 "\"iridescenceTexture\":{\"index\":0},"
                                 "\"iridescenceIor\":1.8,\"iridescenceThicknessMinimum\":500,"
                                 "\"iridescenceThicknessMaximum\":200,"
                                 "\"iridescenceThicknessTexture\":{\"index\":1,\"texCoord\":1}}"))
            .materials[0];
    EXPECT_FLOAT_EQ(m.iridescence.factor, 0.8f);
    EXPECT_FLOAT_EQ(m.iridescence.ior, 1.8f);
    EXPECT_FLOAT_EQ(m.iridescence.thicknessMinimum, 500.0f);  // the minimum may exceed the maximum
    EXPECT_FLOAT_EQ(m.iridescence.thicknessMaximum, 200.0f);
    EXPECT_TRUE(m.iridescence.texture.present());
    EXPECT_TRUE(m.iridescence.thicknessTexture.present());
    EXPECT_EQ(m.iridescence.thicknessTexture.texCoord, 1);
}

TEST(GltfMaterialExtensions, IridescenceOutsideTheSchemaIsAnError) {
    EXPECT_THAT(loadError(layeredTriangle(
                    "iri-f.gltf", "\"KHR_materials_iridescence\":{\"iridescenceFactor\":1.2}")),
                HasSubstr("iri-f.gltf: materials[0] \"paint\": KHR_materials_iridescence: "
                          "iridescenceFactor is 1.2; "
                          "expected a number in [0, 1]"));
    EXPECT_THAT(
        loadError(layeredTriangle("iri-i.gltf",
                                  "\"KHR_materials_iridescence\":{\"iridescenceIor\":0.9}")),
        HasSubstr(
            "KHR_materials_iridescence: iridescenceIor is 0.9; expected a number in [1, inf]"));
    EXPECT_THAT(
        loadError(layeredTriangle(
            "iri-t.gltf", "\"KHR_materials_iridescence\":{\"iridescenceThicknessMaximum\":-5}")),
        HasSubstr("KHR_materials_iridescence: iridescenceThicknessMaximum is -5; expected a number "
                  "in [0, inf]"));
    EXPECT_THAT(
        loadError(layeredTriangle(
            "iri-s.gltf",
            "\"KHR_materials_iridescence\":{\"iridescenceThicknessMinimum\":\"thin\"}")),
        HasSubstr("KHR_materials_iridescence: iridescenceThicknessMinimum must be a number"));
    EXPECT_THAT(
        loadError(layeredTriangle(
            "iri-x.gltf", "\"KHR_materials_iridescence\":{\"iridescenceTexture\":{\"index\":7}}")),
        HasSubstr(
            "KHR_materials_iridescence iridescenceTexture: texture 7 out of range (2 textures)"));
}

}  // namespace
}  // namespace pbr
