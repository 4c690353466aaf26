// Every third-party model under the shared asset root loads, with spot checks of real values.
#include <chrono>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "core/error.h"
#include "load_error.h"
#include "unsupported_extensions.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

std::filesystem::path modelsRoot() { return test::assetRoot() / "models"; }

Model load(const std::string& relative) { return loadGltf(modelsRoot() / relative); }

TEST(SampleModels, EveryModelLoads) {
    REQUIRE_ASSETS();
    size_t files = 0, rejected = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(modelsRoot())) {
        const auto ext = entry.path().extension();
        if (ext != ".gltf" && ext != ".glb") continue;
        ++files;
        SCOPED_TRACE(entry.path().string());
        if (const std::string needs = test::notYetSupportedRequirement(entry.path()); !needs.empty()) {
            EXPECT_THAT(test::loadError(entry.path()), HasSubstr("requires unsupported extension " + needs));
            ++rejected;
            continue;
        }
        Model m;
        ASSERT_NO_THROW(m = loadGltf(entry.path()));
        EXPECT_FALSE(m.instances.empty());
        EXPECT_GT(m.triangleCount(), 0u);
        for (const Mesh& mesh : m.meshes)
            for (const Primitive& p : mesh.primitives) {
                const size_t perPrimitive = p.topology == Topology::Triangles ? 3
                                            : p.topology == Topology::Lines   ? 2
                                                                              : 1;
                EXPECT_EQ(p.indices.size() % perPrimitive, 0u);
                for (uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size());
                EXPECT_LE(p.boundsMin.x, p.boundsMax.x);
                if (p.material >= 0 && m.materials[size_t(p.material)].normal.present()) {
                    EXPECT_TRUE(p.hasTangents);
                }
            }
        for (const ImageData& img : m.images) EXPECT_EQ(img.rgba.size(), size_t(img.width) * img.height * 4);
    }
    EXPECT_GE(files, 20u);
    RecordProperty("rejected_for_unsupported_extensions", int(rejected));
}

TEST(SampleModels, DamagedHelmet) {
    REQUIRE_ASSETS();
    for (const char* form : {"DamagedHelmet/glTF/DamagedHelmet.gltf", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb"}) {
        SCOPED_TRACE(form);
        const auto start = std::chrono::steady_clock::now();
        const Model m = load(form);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        RecordProperty(std::string("load_seconds_") + (std::string(form).ends_with("glb") ? "glb" : "gltf"),
                       std::to_string(seconds));
        ASSERT_EQ(m.meshes.size(), 1u);
        ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
        const Primitive& p = m.meshes[0].primitives[0];
        EXPECT_EQ(p.indices.size(), 46356u);
        EXPECT_EQ(p.vertices.size(), 14556u);
        EXPECT_EQ(m.triangleCount(), 15452u);
        EXPECT_TRUE(p.hasTangents);  // generated: the file has no TANGENT
        ASSERT_EQ(m.materials.size(), 1u);
        const Material& mat = m.materials[0];
        EXPECT_TRUE(mat.baseColor.present() && mat.metallicRoughness.present() && mat.normal.present() &&
                    mat.occlusion.present() && mat.emissive.present());
        EXPECT_EQ(mat.emissiveFactor, glm::vec3(1.0f));
        ASSERT_EQ(m.images.size(), 5u);
        for (const ImageData& img : m.images) {
            EXPECT_EQ(img.width, 2048);
            EXPECT_EQ(img.height, 2048);
        }
        // The node's rotation (+90° about X) is in the instance.
        EXPECT_NEAR(m.instances.at(0).world[1][2], 1.0f, 1e-5f);
        EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
        EXPECT_LT(seconds, 5.0);
    }
}

TEST(SampleModels, BoomBoxWarnsAboutSpecularGlossiness) {
    REQUIRE_ASSETS();
    const Model m = load("BoomBox/glTF-pbrSpecularGlossiness/BoomBox.gltf");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(m.warnings[0], HasSubstr("KHR_materials_pbrSpecularGlossiness"));
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_TRUE(m.materials[0].occlusion.present());
    EXPECT_EQ(m.images.size(), 5u);  // the spec-gloss textures are not decoded
    EXPECT_NEAR(m.instances.at(0).world[0][0], 80.0f, 1e-3f);
    EXPECT_TRUE(m.meshes[0].primitives[0].hasTangents);
}

TEST(SampleModels, MultiUvTestUsesTexCoord1) {
    REQUIRE_ASSETS();
    const Model m = load("MultiUVTest/glTF/MultiUVTest.gltf");
    bool usesSet1 = false;
    for (const Material& mat : m.materials)
        usesSet1 = usesSet1 || (mat.emissive.present() && mat.emissive.texCoord == 1) ||
                   (mat.baseColor.present() && mat.baseColor.texCoord == 1);
    EXPECT_TRUE(usesSet1);
    EXPECT_EQ(m.cameras.size(), 1u);
    // TEXCOORD_1 differs from TEXCOORD_0 somewhere.
    const auto& v = m.meshes.at(0).primitives.at(0).vertices;
    EXPECT_TRUE(std::any_of(v.begin(), v.end(), [](const Vertex& x) { return x.uv0 != x.uv1; }));
}

TEST(SampleModels, TextureTransformTestHasTransforms) {
    REQUIRE_ASSETS();
    const Model m = load("TextureTransformTest/glTF/TextureTransformTest.gltf");
    int offsets = 0, rotations = 0, scales = 0;
    for (const Material& mat : m.materials) {
        const TextureTransform& t = mat.baseColor.transform;
        offsets += t.offset != glm::vec2(0.0f);
        rotations += t.rotation != 0.0f;
        scales += t.scale != glm::vec2(1.0f);
    }
    EXPECT_GT(offsets, 0);
    EXPECT_GT(rotations, 0);
    EXPECT_GT(scales, 0);
    ASSERT_FALSE(m.samplers.empty());
    EXPECT_EQ(m.samplers[0].wrapS, Wrap::ClampToEdge);
    EXPECT_EQ(m.meshes.size(), 9u);
}

TEST(SampleModels, SmallerChecks) {
    REQUIRE_ASSETS();
    const Model colors = load("BoxVertexColors/glTF/BoxVertexColors.gltf");
    EXPECT_EQ(colors.meshes.at(0).primitives.at(0).material, -1);
    const auto& cv = colors.meshes[0].primitives[0].vertices;
    EXPECT_TRUE(std::any_of(cv.begin(), cv.end(), [](const Vertex& x) { return x.color != glm::vec4(1.0f); }));

    const Model cams = load("Cameras/glTF/Cameras.gltf");
    ASSERT_EQ(cams.cameras.size(), 2u);
    EXPECT_NE(cams.cameras[0].perspective, cams.cameras[1].perspective);

    const Model emissive = load("EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf");
    EXPECT_TRUE(std::any_of(emissive.materials.begin(), emissive.materials.end(),
                            [](const Material& mat) { return mat.emissiveStrength > 1.0f; }));

    const Model alpha = load("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf");
    int masks = 0, blends = 0;
    for (const Material& mat : alpha.materials) {
        masks += mat.alphaMode == AlphaMode::Mask;
        blends += mat.alphaMode == AlphaMode::Blend;
    }
    EXPECT_GE(masks, 3);
    EXPECT_GE(blends, 1);

    const Model spheres = load("MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf");
    EXPECT_EQ(spheres.materials.size(), 98u);
    EXPECT_EQ(spheres.meshes.size(), 102u);
}

}  // namespace
}  // namespace pbr
