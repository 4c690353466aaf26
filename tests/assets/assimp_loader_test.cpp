// OBJ/FBX/PLY/STL/DAE through Assimp (docs/other-formats.md): the hand-written files of
// tests/data/assimp load into the geometry, materials and units their text states.
#include "assets/assimp_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "assets/assimp_material.h"
#include "assets/model_loader.h"
#include "core/error.h"
#include "gltf_builder.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path assimpData(const std::string& name) {
    return fs::path(PBR_SOURCE_DIR) / "tests" / "data" / "assimp" / name;
}

std::string modelLoadError(const fs::path& path) {
    try {
        loadModel(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

const Material& materialNamed(const Model& m, const std::string& name) {
    for (const Material& mat : m.materials)
        if (mat.name == name) return mat;
    throw std::runtime_error("no material " + name);
}

const Primitive& primitiveOfMesh(const Model& m, const std::string& mesh) {
    for (const Mesh& me : m.meshes)
        if (me.name == mesh) return me.primitives.at(0);
    throw std::runtime_error("no mesh " + mesh);
}

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float eps = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

// Each triangle's stored normals against the normal of its corners (winding is front-facing).
void expectNormalsMatchFaces(const Primitive& p) {
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const Vertex* v[3] = {&p.vertices[p.indices[t]], &p.vertices[p.indices[t + 1]],
                              &p.vertices[p.indices[t + 2]]};
        const glm::vec3 face = glm::normalize(
            glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position));
        for (const Vertex* c : v)
            EXPECT_GT(glm::dot(c->normal, face), 0.999f) << "triangle " << t / 3;
    }
}

TEST(AssimpLoader, PicksTheLoaderByExtensionCaseInsensitively) {
    EXPECT_EQ(modelFormatFor("a/b.OBJ"), ModelFormat::Obj);
    EXPECT_EQ(modelFormatFor("b.Fbx"), ModelFormat::Fbx);
    EXPECT_EQ(modelFormatFor("b.ply"), ModelFormat::Ply);
    EXPECT_EQ(modelFormatFor("b.STL"), ModelFormat::Stl);
    EXPECT_EQ(modelFormatFor("b.dae"), ModelFormat::Dae);
    EXPECT_EQ(modelFormatFor("b.GLB"), ModelFormat::Gltf);
    EXPECT_EQ(modelFormatFor("b.gltf"), ModelFormat::Gltf);
    EXPECT_EQ(modelFormatFor("b.3ds"), std::nullopt);
    EXPECT_EQ(modelFormatFor("noextension"), std::nullopt);
}

TEST(AssimpLoader, ObjCubeIsTriangulatedWithItsNormalsAndBounds) {
    const Model m = loadModel(assimpData("cube.obj"));
    ASSERT_EQ(m.meshes.size(), 2u);  // one per `o`, each with one material
    ASSERT_EQ(m.instances.size(), 2u);
    EXPECT_EQ(m.triangleCount(), 12u);  // 6 quads
    for (const Mesh& mesh : m.meshes) {
        const Primitive& p = mesh.primitives.at(0);
        EXPECT_EQ(p.indices.size(), 18u);
        EXPECT_EQ(p.vertices.size(), 12u);  // 3 faces x 4 corners (position, normal, UV differ)
        expectNormalsMatchFaces(p);
    }
    expectVec3Near(m.boundsMin(), glm::vec3(-0.5f));
    expectVec3Near(m.boundsMax(), glm::vec3(0.5f));
    EXPECT_EQ(m.materials.size(), 2u) << "Assimp's unused DefaultMaterial is dropped";
    EXPECT_EQ(m.files.size(), 2u);  // cube.obj, cube.mtl
}

TEST(AssimpLoader, ObjMaterialsMapToMetallicRoughness) {
    const Model m = loadModel(assimpData("cube.obj"));
    const Material& metal = materialNamed(m, "metal");  // Kd 0.8 0.4 0.2, Pr 0.3, Pm 1
    expectVec3Near(glm::vec3(metal.baseColorFactor), {0.8f, 0.4f, 0.2f});
    EXPECT_FLOAT_EQ(metal.baseColorFactor.a, 1.0f);
    EXPECT_FLOAT_EQ(metal.metallicFactor, 1.0f);
    EXPECT_FLOAT_EQ(metal.roughnessFactor, 0.3f) << "Pr wins over Ns 10";
    EXPECT_EQ(metal.alphaMode, AlphaMode::Opaque);

    const Material& plastic = materialNamed(m, "plastic");  // Kd 0.1 0.5 0.9, Ns 98, d 0.5, Ke
    expectVec3Near(glm::vec3(plastic.baseColorFactor), {0.1f, 0.5f, 0.9f});
    EXPECT_FLOAT_EQ(plastic.baseColorFactor.a, 0.5f);
    EXPECT_EQ(plastic.alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(plastic.metallicFactor, 0.0f);
    EXPECT_NEAR(plastic.roughnessFactor, 0.376060f, 1e-5f);  // (2 / (98 + 2))^(1/4)
    expectVec3Near(plastic.emissiveFactor, {0.2f, 0.1f, 0.0f});
    EXPECT_EQ(primitiveOfMesh(m, "back_left_bottom").material, &plastic - m.materials.data());
}

TEST(AssimpLoader, PhongExponentToRoughness) {
    // Beckmann alpha = sqrt(2 / (Ns + 2)) (Walter et al. 2007); roughness = sqrt(alpha).
    EXPECT_FLOAT_EQ(roughnessFromPhongExponent(0.0f), 1.0f);
    EXPECT_NEAR(roughnessFromPhongExponent(2.0f), 0.840896f, 1e-6f);  // 0.5^(1/4)
    EXPECT_NEAR(roughnessFromPhongExponent(30.0f), 0.5f, 1e-6f);      // (1/16)^(1/4)
    EXPECT_NEAR(roughnessFromPhongExponent(510.0f), 0.25f, 1e-6f);    // (1/256)^(1/4)
    EXPECT_FLOAT_EQ(roughnessFromPhongExponent(-5.0f), 1.0f);
}

TEST(AssimpLoader, ObjUvsAreFlippedToGltfsTopLeftOrigin) {
    const Model m = loadModel(assimpData("textured.obj"));
    const Primitive& quad = primitiveOfMesh(m, "quad");
    ASSERT_EQ(quad.vertices.size(), 4u);
    for (const Vertex& v : quad.vertices) {
        // OBJ: vt (x, y) at position (x, y), v = 0 at the image's bottom; glTF: v = 0 at the top.
        EXPECT_FLOAT_EQ(v.uv0.x, v.position.x);
        EXPECT_FLOAT_EQ(v.uv0.y, 1.0f - v.position.y);
    }
}

TEST(AssimpLoader, ObjTextureSlots) {
    const Model m = loadModel(assimpData("textured.obj"));
    const Material& mat = materialNamed(m, "pbr_maps");
    ASSERT_TRUE(mat.baseColor.present());
    EXPECT_EQ(m.images[size_t(mat.baseColor.image)].width, 8);
    ASSERT_GE(mat.baseColor.sampler, 0) << "-clamp on";
    EXPECT_EQ(m.samplers[size_t(mat.baseColor.sampler)].wrapS, Wrap::ClampToEdge);
    EXPECT_EQ(m.samplers[size_t(mat.baseColor.sampler)].wrapT, Wrap::ClampToEdge);
    EXPECT_EQ(mat.emissive.image, mat.baseColor.image) << "one image per file";
    expectVec3Near(mat.emissiveFactor, glm::vec3(1.0f));  // map_Ke without Ke
    EXPECT_FLOAT_EQ(mat.metallicFactor, 1.0f);            // maps without Pr/Pm: the map alone
    EXPECT_FLOAT_EQ(mat.roughnessFactor, 1.0f);

    // map_Pr (2x2: 0, 64 / 128, 255) → G, map_Pm (1x1: 200, sampled nearest) → B.
    ASSERT_TRUE(mat.metallicRoughness.present());
    const ImageData& mr = m.images[size_t(mat.metallicRoughness.image)];
    ASSERT_EQ(mr.width, 2);
    ASSERT_EQ(mr.height, 2);
    const uint8_t rough[4] = {0, 64, 128, 255};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(mr.rgba[size_t(i) * 4 + 1], rough[i]) << "texel " << i;
        EXPECT_EQ(mr.rgba[size_t(i) * 4 + 2], 200) << "texel " << i;
    }

    ASSERT_TRUE(mat.normal.present());
    EXPECT_FLOAT_EQ(mat.normalScale, 0.5f);  // -bm 0.5
    const Primitive& quad = primitiveOfMesh(m, "quad");
    EXPECT_TRUE(quad.hasTangents);
    for (const Vertex& v : quad.vertices) {
        expectVec3Near(glm::vec3(v.tangent), {1.0f, 0.0f, 0.0f});  // along +U = +x
        // cross(N, T) * w points along -V (glTF's up in texture space) = +y here.
        expectVec3Near(glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w,
                       {0.0f, 1.0f, 0.0f});
    }
    EXPECT_EQ(m.images.size(), 3u);  // checker, packed metallic-roughness, normal map
}

TEST(AssimpLoader, GreyBumpMapIsNotANormalMapAndMissingNormalsAreFlat) {
    const Model m = loadModel(assimpData("textured.obj"));
    EXPECT_FALSE(materialNamed(m, "bump_only").normal.present());
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_THAT(m.warnings[0], HasSubstr("grey-height.png' is a grey height map"));
    const Primitive& tri = primitiveOfMesh(m, "tri");  // corners (0,0,1) (1,0,1) (0,1,2), no vn
    ASSERT_EQ(tri.vertices.size(), 3u);
    // cross((1,0,0), (0,1,1)) = (0,-1,1), normalised.
    for (const Vertex& v : tri.vertices) expectVec3Near(v.normal, {0.0f, -0.707107f, 0.707107f});
    EXPECT_FALSE(tri.hasTangents);
}

TEST(AssimpLoader, PlyTriangleWithVertexColours) {
    const Model m = loadModel(assimpData("triangle.ply"));
    ASSERT_EQ(m.meshes.size(), 1u);
    const Primitive& p = m.meshes[0].primitives.at(0);
    ASSERT_EQ(p.indices.size(), 3u);
    expectVec3Near(m.boundsMin(), {0.0f, 0.0f, 0.0f});
    expectVec3Near(m.boundsMax(), {2.0f, 1.0f, 1.0f});
    for (const Vertex& v : p.vertices) {
        // Generated, flat, counter-clockwise front: cross((2,0,0), (0,1,1)) = (0,-2,2), normalised.
        expectVec3Near(v.normal, {0.0f, -0.707107f, 0.707107f});
        // 8-bit sRGB → linear by the sRGB formula: 255 → 1, 0 → 0, 188 → ((188/255 + 0.055)
        // / 1.055)^2.4.
        const float blue = std::pow((188.0f / 255.0f + 0.055f) / 1.055f, 2.4f);
        const glm::vec3 expected = v.position.x > 1.0f   ? glm::vec3(0, 1, 0)
                                   : v.position.y > 0.5f ? glm::vec3(0, 0, blue)
                                                         : glm::vec3(1, 0, 0);
        expectVec3Near(glm::vec3(v.color), expected);
    }
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_FLOAT_EQ(m.materials[0].metallicFactor, 0.0f);
    EXPECT_FLOAT_EQ(m.materials[0].roughnessFactor, 1.0f);
}

TEST(AssimpLoader, StlKeepsItsFacetNormals) {
    const Model m = loadModel(assimpData("tetra.stl"));
    EXPECT_EQ(m.triangleCount(), 4u);
    expectVec3Near(m.boundsMin(), glm::vec3(0.0f));
    expectVec3Near(m.boundsMax(), glm::vec3(1.0f));
    expectNormalsMatchFaces(m.meshes.at(0).primitives.at(0));
}

TEST(AssimpLoader, DaeUnitAndUpAxisBecomeMetresAndYUp) {
    // Corners at 100 cm on x, 200 cm on y and 300 cm on z of a Z-up file: in glTF's frame
    // (x, y, z) → (x, z, −y), in metres.
    const Model m = loadModel(assimpData("triangle-zup-cm.dae"));
    expectVec3Near(m.boundsMin(), {0.0f, 0.0f, -2.0f});
    expectVec3Near(m.boundsMax(), {1.0f, 3.0f, 0.0f});
    const Material& red = materialNamed(m, "red");
    expectVec3Near(glm::vec3(red.baseColorFactor), {0.7f, 0.1f, 0.1f});
    EXPECT_NEAR(red.roughnessFactor, 0.5f, 1e-6f);  // shininess 30
}

TEST(AssimpLoader, FbxUnitScaleAndUpAxisBecomeMetresAndYUp) {
    // make_fbx.py: 100 x 200 x 300 cm along Blender's x, y, z (Z up), standing on z = 0.
    const Model m = loadModel(assimpData("box-zup-cm.fbx"));
    EXPECT_EQ(m.triangleCount(), 12u);
    expectVec3Near(m.boundsMin(), {-0.5f, 0.0f, -1.0f}, 1e-4f);
    expectVec3Near(m.boundsMax(), {0.5f, 3.0f, 1.0f}, 1e-4f);
    const Material& paint = materialNamed(m, "paint");
    expectVec3Near(glm::vec3(paint.baseColorFactor), {0.2f, 0.4f, 0.6f});
    EXPECT_NEAR(paint.roughnessFactor, 0.25f, 1e-6f);
    EXPECT_FLOAT_EQ(paint.metallicFactor, 0.0f) << "FBX has no metallic key Assimp reports";
}

TEST(AssimpLoader, AxisConversionMatrix) {
    EXPECT_EQ(axisConversionMatrix(1, 1, 2, 1, 0, 1), glm::mat4(1.0f));  // already +Y up, +Z front
    const std::optional<glm::mat4> zUp = axisConversionMatrix(2, 1, 1, -1, 0, 1);
    ASSERT_TRUE(zUp);
    expectVec3Near(glm::vec3(*zUp * glm::vec4(0, 0, 1, 0)), {0, 1, 0});   // up stays up
    expectVec3Near(glm::vec3(*zUp * glm::vec4(0, 1, 0, 0)), {0, 0, -1});  // -Y front → +Z
    expectVec3Near(glm::vec3(*zUp * glm::vec4(1, 0, 0, 0)), {1, 0, 0});
    EXPECT_EQ(axisConversionMatrix(1, 1, 1, 1, 0, 1), std::nullopt);
    EXPECT_EQ(axisConversionMatrix(3, 1, 2, 1, 0, 1), std::nullopt);
}

TEST(AssimpLoader, MissingBadAndUnknownFilesNameTheFile) {
    const fs::path dir = test::testDir();
    EXPECT_THAT(modelLoadError(dir / "nothing.obj"),
                HasSubstr((dir / "nothing.obj").string() + ": no such file"));
    const fs::path bad =
        test::writeFile(dir, "bad.ply", "ply\nformat ascii 1.0\nelement vertex x\nend_header\n");
    EXPECT_THAT(modelLoadError(bad),
                HasSubstr(bad.string() + ": cannot be read by Assimp: Invalid .ply file"));
    const fs::path truncated =
        test::writeFile(dir, "truncated.ply", "ply\nformat binary_big_endian 1.0\n");
    EXPECT_THAT(modelLoadError(truncated),
                HasSubstr(truncated.string() + ": PLY header has no 'end_header' line"));
    const fs::path fbx = test::writeFile(dir, "bad.fbx", "Kaydara FBX Binary  \x00 garbage");
    EXPECT_THAT(modelLoadError(fbx), HasSubstr(fbx.string() + ": cannot be read by Assimp: "));
    const fs::path unknown = test::writeFile(dir, "mesh.3ds", "x");
    const std::string unknownMessage = modelLoadError(unknown);
    EXPECT_THAT(unknownMessage, HasSubstr(unknown.string() + ": unsupported model format '.3ds'"));
    EXPECT_THAT(unknownMessage, HasSubstr(".gltf, .glb, .obj, .fbx, .ply, .stl, .dae"));
    fs::create_directory(dir / "folder.obj");
    EXPECT_THAT(modelLoadError(dir / "folder.obj"), HasSubstr("folder.obj: is a directory"));
}

TEST(AssimpLoader, TextureProblemsNameMaterialAndFile) {
    const fs::path dir = test::testDir();
    const std::string quad =
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl skin\nf 1/1 2/1 3/1\n";
    test::writeFile(dir, "m.mtl", "newmtl skin\nmap_Kd missing.png\n");
    const fs::path obj = test::writeFile(dir, "m.obj", quad);
    const std::string missing = modelLoadError(obj);
    EXPECT_THAT(missing,
                HasSubstr(obj.string() +
                          ": material \"skin\": Diffuse texture 'missing.png': no such file"));

    test::writeFile(dir, "m.mtl", "newmtl skin\nmap_Kd ../outside.png\n");
    EXPECT_THAT(modelLoadError(obj), HasSubstr("outside the model's folder"));

    fs::remove(dir / "m.mtl");  // a missing material library leaves Assimp's default material
    const Model m = loadModel(obj);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_THAT(m.warnings[0], HasSubstr("m.mtl' not found"));
}

TEST(AssimpLoader, SceneChoiceIsOnlyForGltf) {
    EXPECT_THROW(loadModel(assimpData("tetra.stl"), {.sceneIndex = 0}), InputError);
}

}  // namespace
}  // namespace pbr
