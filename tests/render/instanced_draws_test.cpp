// Instanced draws: the instances of one primitive (EXT_mesh_gpu_instancing) are one draw call
// whose per-instance matrices come from the instance buffer, in the forward and the shadow pass.
// The reference is the same solid placed as separate scene models with the same transforms:
// each has its own material set, so those are never merged and go through one draw each.
#include <gtest/gtest.h>

#include <fstream>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

struct InstanceTrs {
    glm::vec3 translation;
    glm::quat rotation;
    glm::vec3 scale;
};

// The asymmetric solid with `instances` on its node as EXT_mesh_gpu_instancing accessors, which
// live in a second data-URI buffer.
std::filesystem::path writeInstancedSolid(const std::filesystem::path& dir, const std::vector<InstanceTrs>& instances) {
    std::ifstream in(writeAsymmetricSolidGltf(dir));
    nlohmann::json doc = nlohmann::json::parse(in);
    std::vector<float> values;
    for (const InstanceTrs& i : instances) values.insert(values.end(), {i.translation.x, i.translation.y, i.translation.z});
    for (const InstanceTrs& i : instances)
        values.insert(values.end(), {i.rotation.x, i.rotation.y, i.rotation.z, i.rotation.w});
    for (const InstanceTrs& i : instances) values.insert(values.end(), {i.scale.x, i.scale.y, i.scale.z});
    std::vector<uint8_t> bytes(values.size() * sizeof(float));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    const int buffer = int(doc["buffers"].size()), firstView = int(doc["bufferViews"].size());
    const int firstAccessor = int(doc["accessors"].size());
    doc["buffers"].push_back({{"uri", "data:application/octet-stream;base64," + base64(bytes)}, {"byteLength", bytes.size()}});
    const size_t n = instances.size();
    const std::array<std::pair<const char*, size_t>, 3> parts = {{{"VEC3", 3}, {"VEC4", 4}, {"VEC3", 3}}};
    size_t offset = 0;
    for (size_t k = 0; k < parts.size(); ++k) {
        const size_t length = n * parts[k].second * sizeof(float);
        doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", offset}, {"byteLength", length}});
        doc["accessors"].push_back({{"bufferView", firstView + int(k)}, {"componentType", kFloat}, {"count", n},
                                    {"type", parts[k].first}});
        offset += length;
    }
    doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {
        {"TRANSLATION", firstAccessor}, {"ROTATION", firstAccessor + 1}, {"SCALE", firstAccessor + 2}};
    doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    return writeFile(dir, "instanced.gltf", doc.dump());
}

int differingPixels(const pbr::Image& a, const pbr::Image& b, float tol) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (glm::any(glm::greaterThan(glm::abs(pixel(a, x, y) - pixel(b, x, y)), glm::vec4(tol)))) ++n;
    return n;
}

TEST(InstancedDraws, InstancesOfOnePrimitiveAreOneDrawAndRenderLikeSeparateModels) {
    // Three instances that can share a draw, then a mirrored one (its winding flips: a draw of
    // its own), all casting shadows on each other under a point light.
    const glm::quat turn = glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    const std::vector<InstanceTrs> instances = {{{-1.4f, -0.3f, 0.0f}, glm::quat(1, 0, 0, 0), glm::vec3(0.5f)},
                                                {{0.0f, 0.0f, -0.6f}, turn, {0.6f, 0.4f, 0.5f}},
                                                {{1.3f, 0.4f, 0.2f}, glm::inverse(turn), glm::vec3(0.45f)},
                                                {{0.1f, -1.1f, 0.4f}, glm::quat(1, 0, 0, 0), {-0.5f, 0.5f, 0.5f}}};
    pbr::Scene scene = darkSphereScene(96);
    scene.camera.position = {0.5f, 1.2f, 4.5f};
    scene.render.ambient = 0.05f;
    scene.lights = {pointLight({-2.0f, 4.0f, 3.0f}, 1.0f, 6.0f)};
    scene.render.shadows = true;

    const std::filesystem::path dir = testDir();
    scene.models = {gltfModel(writeInstancedSolid(dir, instances))};
    pbr::RenderStats instancedStats;
    const pbr::Image instanced = sharedRenderer().render(pbr::loadScene(scene, instancedStats), instancedStats);

    scene.models.clear();
    const std::filesystem::path solid = writeAsymmetricSolidGltf(dir);
    for (const InstanceTrs& i : instances) {
        pbr::ModelDesc m = gltfModel(solid, i.translation);
        m.transform.rotation = i.rotation;
        m.transform.scale = i.scale;
        scene.models.push_back(m);
    }
    pbr::RenderStats separateStats;
    const pbr::Image separate = sharedRenderer().render(pbr::loadScene(scene, separateStats), separateStats);

    EXPECT_EQ(instancedStats.drawCalls, 2u) << "three instances in one draw, the mirrored one in another";
    EXPECT_EQ(separateStats.drawCalls, 4u);
    ASSERT_GT(coveredPixels(separate), 2000);
    EXPECT_EQ(coveredPixels(instanced), coveredPixels(separate));
    EXPECT_LE(differingPixels(instanced, separate, 1e-4f), 4) << "instanced draws do not place each instance";
}

}  // namespace
