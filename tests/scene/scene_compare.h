// Field-by-field comparison of two Scenes, for round-trip tests (exact: the dump must be lossless).
#pragma once

#include <gtest/gtest.h>

#include "scene/scene.h"

namespace pbr::test {

inline void expectSameOverride(const MaterialOverride& a, const MaterialOverride& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.baseColorFactor, b.baseColorFactor);
    EXPECT_EQ(a.metallicFactor, b.metallicFactor);
    EXPECT_EQ(a.roughnessFactor, b.roughnessFactor);
    EXPECT_EQ(a.emissiveFactor, b.emissiveFactor);
    EXPECT_EQ(a.emissiveStrength, b.emissiveStrength);
    EXPECT_EQ(a.normalScale, b.normalScale);
    EXPECT_EQ(a.occlusionStrength, b.occlusionStrength);
    EXPECT_EQ(a.alphaMode, b.alphaMode);
    EXPECT_EQ(a.alphaCutoff, b.alphaCutoff);
    EXPECT_EQ(a.doubleSided, b.doubleSided);
    EXPECT_EQ(a.baseColorTexture, b.baseColorTexture);
    EXPECT_EQ(a.metallicRoughnessTexture, b.metallicRoughnessTexture);
    EXPECT_EQ(a.normalTexture, b.normalTexture);
    EXPECT_EQ(a.occlusionTexture, b.occlusionTexture);
    EXPECT_EQ(a.emissiveTexture, b.emissiveTexture);
    EXPECT_EQ(a.heightTexture, b.heightTexture);
    EXPECT_EQ(a.heightScale, b.heightScale);
}

// Everything but sourceFile (and MaterialOverride::where, which names the file).
inline void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.version, b.version);
    ASSERT_EQ(a.models.size(), b.models.size());
    for (size_t i = 0; i < a.models.size(); ++i) {
        SCOPED_TRACE("model " + std::to_string(i));
        const ModelDesc &x = a.models[i], &y = b.models[i];
        EXPECT_EQ(x.path, y.path);
        EXPECT_EQ(x.builtin, y.builtin);
        EXPECT_EQ(x.visible, y.visible);
        EXPECT_EQ(x.parallax, y.parallax);
        EXPECT_EQ(x.gltfSceneIndex, y.gltfSceneIndex);
        EXPECT_EQ(x.gltfSceneName, y.gltfSceneName);
        EXPECT_EQ(x.transform.translation, y.transform.translation);
        EXPECT_EQ(x.transform.rotation, y.transform.rotation);
        EXPECT_EQ(x.transform.scale, y.transform.scale);
        EXPECT_EQ(x.transform.matrix, y.transform.matrix);
        ASSERT_EQ(x.materials.size(), y.materials.size());
        for (size_t m = 0; m < x.materials.size(); ++m) expectSameOverride(x.materials[m], y.materials[m]);
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
        SCOPED_TRACE("light " + std::to_string(i));
        const LightDesc &x = a.lights[i], &y = b.lights[i];
        EXPECT_EQ(x.type, y.type);
        EXPECT_EQ(x.color, y.color);
        EXPECT_EQ(x.intensity, y.intensity);
        EXPECT_EQ(x.enabled, y.enabled);
        if (x.type != LightType::Directional) {
            EXPECT_EQ(x.position, y.position);
            EXPECT_EQ(x.r0, y.r0);
        }
        if (x.type != LightType::Point) {
            EXPECT_EQ(x.direction, y.direction);
        }
        if (x.type == LightType::Spot) {
            EXPECT_EQ(x.innerConeDeg, y.innerConeDeg);
            EXPECT_EQ(x.outerConeDeg, y.outerConeDeg);
        }
    }
    EXPECT_EQ(a.environment.kind, b.environment.kind);
    EXPECT_EQ(a.environment.file, b.environment.file);
    EXPECT_EQ(a.environment.faces, b.environment.faces);
    EXPECT_EQ(a.environment.color, b.environment.color);
    EXPECT_EQ(a.environment.rotationDeg, b.environment.rotationDeg);
    EXPECT_EQ(a.environment.intensity, b.environment.intensity);
    EXPECT_EQ(a.camera.mode, b.camera.mode);
    if (a.camera.mode == CameraMode::LookAt) {
        EXPECT_EQ(a.camera.position, b.camera.position);
        EXPECT_EQ(a.camera.target, b.camera.target);
        EXPECT_EQ(a.camera.up, b.camera.up);
    }
    if (a.camera.mode == CameraMode::Gltf) {
        EXPECT_EQ(a.camera.model, b.camera.model);
        EXPECT_EQ(a.camera.gltfName, b.camera.gltfName);
        EXPECT_EQ(a.camera.gltfIndex.value_or(0), b.camera.gltfIndex.value_or(0));
    } else {
        EXPECT_EQ(a.camera.fovDeg, b.camera.fovDeg);
        EXPECT_EQ(a.camera.nearPlane, b.camera.nearPlane);
        EXPECT_EQ(a.camera.farPlane, b.camera.farPlane);
    }
    const RenderSettings &r = a.render, &s = b.render;
    EXPECT_EQ(r.width, s.width);
    EXPECT_EQ(r.height, s.height);
    EXPECT_EQ(r.msaa, s.msaa);
    EXPECT_EQ(r.ibl, s.ibl);
    EXPECT_EQ(r.iblSamples, s.iblSamples);
    EXPECT_EQ(r.iblDiffuse, s.iblDiffuse);
    EXPECT_EQ(r.exposureEV, s.exposureEV);
    EXPECT_EQ(r.toneMapper, s.toneMapper);
    EXPECT_EQ(r.view, s.view);
    EXPECT_EQ(r.background, s.background);
    if (r.background == BackgroundKind::Color) {
        EXPECT_EQ(r.backgroundColor, s.backgroundColor);
    }
    EXPECT_EQ(r.ambient, s.ambient);
    EXPECT_EQ(r.useGltfLights, s.useGltfLights);
    EXPECT_EQ(r.parallax, s.parallax);
    EXPECT_EQ(a.outputs, b.outputs);
}

}  // namespace pbr::test
