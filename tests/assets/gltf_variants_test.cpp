// KHR_materials_variants: variant names, per-primitive mappings, choosing a variant, and errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "assets/material_variants.h"
#include "core/error.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// Two triangles (two meshes) and three materials; `mappings0`/`mappings1` are the primitives'
// KHR_materials_variants objects (empty: none), `variants` the document's variant list.
std::filesystem::path variantModel(const std::string& name, const std::string& mappings0,
                                   const std::string& mappings1,
                                   const std::string& variants = "[{\"name\":\"red\"},{\"name\":\"blue\"}]") {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    auto primitive = [&](int material, const std::string& mappings) {
        std::string p = "{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "},\"material\":" + std::to_string(material);
        if (!mappings.empty()) p += ",\"extensions\":{\"KHR_materials_variants\":{\"mappings\":" + mappings + "}}";
        return p + "}";
    };
    const std::string members =
        "\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],"
        "\"nodes\":[{\"mesh\":0},{\"mesh\":1}],\"meshes\":[{\"primitives\":[" + primitive(0, mappings0) +
        "]},{\"primitives\":[" + primitive(0, mappings1) + "]}],"
        "\"materials\":[{\"name\":\"default\"},{\"name\":\"red paint\"},{\"name\":\"blue paint\"}],"
        "\"extensionsUsed\":[\"KHR_materials_variants\"],"
        "\"extensions\":{\"KHR_materials_variants\":{\"variants\":" + variants + "}}";
    return b.write(test::testDir(), name, members);
}

TEST(GltfVariants, NamesAndMappingsAreRead) {
    const Model m = loadGltf(variantModel("v.gltf", "[{\"material\":1,\"variants\":[0]},{\"material\":2,\"variants\":[1]}]",
                                          "[{\"material\":2,\"variants\":[0,1]}]"));
    EXPECT_EQ(m.variants, (std::vector<std::string>{"red", "blue"}));
    const auto& first = m.meshes[0].primitives[0].variantMaterials;
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(first[0], 1);
    EXPECT_EQ(first[1], 2);
    EXPECT_EQ(m.meshes[1].primitives[0].variantMaterials[0], 2);
    EXPECT_EQ(m.meshes[0].primitives[0].material, 0);  // the default until a variant is chosen
    EXPECT_TRUE(m.warnings.empty());
}

TEST(GltfVariants, ChoosingAVariantSwapsOnlyTheMappedPrimitives) {
    Model m = loadGltf(variantModel("v.gltf", "[{\"material\":1,\"variants\":[0]},{\"material\":2,\"variants\":[1]}]", ""));
    selectMaterialVariant(m, "blue", "scene.json:/models/0/variant");
    EXPECT_EQ(m.meshes[0].primitives[0].material, 2);
    EXPECT_EQ(m.meshes[1].primitives[0].material, 0);  // no mapping: keeps its material
    selectMaterialVariant(m, "red", "scene.json:/models/0/variant");
    EXPECT_EQ(m.meshes[0].primitives[0].material, 1);
    try {
        selectMaterialVariant(m, "green", "scene.json:/models/0/variant");
        FAIL() << "an unknown variant must be an error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("scene.json:/models/0/variant"));
        EXPECT_THAT(e.what(), HasSubstr("no material variant 'green' in v.gltf; its variants: 'red', 'blue'"));
    }
}

TEST(GltfVariants, BadMappingsAreErrorsNamingThePrimitive) {
    EXPECT_THAT(test::loadError(variantModel("m.gltf", "[{\"material\":7,\"variants\":[0]}]", "")),
                HasSubstr("meshes[0] primitives[0]: KHR_materials_variants mappings[0]: material 7 out of range (3 materials)"));
    EXPECT_THAT(test::loadError(variantModel("v.gltf", "[{\"material\":1,\"variants\":[5]}]", "")),
                HasSubstr("KHR_materials_variants mappings[0]: variant 5 out of range (the file defines 2)"));
    EXPECT_THAT(test::loadError(variantModel("n.gltf", "", "", "[{\"label\":\"x\"}]")),
                HasSubstr("extensions.KHR_materials_variants.variants[0]: needs a string \"name\""));
}

TEST(GltfVariants, MaterialsVariantsShoeHasItsThreeVariants) {
    REQUIRE_ASSETS();
    Model m = loadGltf(test::assetRoot() / "models/MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf");
    EXPECT_EQ(m.variants, (std::vector<std::string>{"midnight", "beach", "street"}));
    selectMaterialVariant(m, "street", "test");
    EXPECT_EQ(m.meshes[0].primitives[0].material, 2);
}

}  // namespace
}  // namespace pbr
