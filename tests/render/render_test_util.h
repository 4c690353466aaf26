// Shared helpers of the in-process render tests: one validating Renderer per test binary (device
// creation and pipeline JIT cost ~0.5 s), the analytic sphere scene, pixel geometry (which world
// point a pixel sees), image statistics, and small generated glTF files.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "assets/gltf_builder.h"
#include "render/renderer.h"
#include "scene/camera.h"

namespace pbr::test {

// The process-wide validating Renderer. Every validation message throws, so a test that provokes
// one fails with the message.
inline Renderer& sharedRenderer() {
    static Renderer renderer(GpuOptions{.validate = true});
    return renderer;
}

inline Image render(const Scene& scene, Renderer& renderer = sharedRenderer()) {
    RenderStats stats;
    const LoadedScene loaded = loadScene(scene, stats);
    return renderer.render(loaded, stats);
}

inline CameraMatrices cameraOf(const Scene& scene, int width, int height) {
    RenderStats stats;
    return computeCamera(loadScene(scene, stats), float(width) / float(height));
}

// The builtin unit sphere at the origin in the dark: no IBL, no ambient, black uniform
// environment, transparent background, no MSAA, seen from (0, 0, 4) down −Z with +Y up. The
// image is odd-sized so the centre pixel's sample is exactly on the optical axis, which hits the
// sphere's vertex at (0, 0, 1) (normal +Z). The single-scattering BRDF at the material's own
// roughness, so closed forms apply: multiple scattering and specular anti-aliasing are off (their
// own tests, tests/render/shading_terms_test.cpp, switch them on).
inline Scene darkSphereScene(int size = 65) {
    Scene scene;
    ModelDesc sphere;
    sphere.builtin = "sphere";
    scene.models.push_back(sphere);
    scene.environment.kind = EnvironmentKind::Uniform;
    scene.environment.color = glm::vec3(0.0f);
    scene.camera.mode = CameraMode::LookAt;
    scene.camera.position = {0.0f, 0.0f, 4.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fovDeg = 35.0f;
    scene.render.width = size;
    scene.render.height = size;
    scene.render.msaa = 1;
    scene.render.ibl = IblMode::Off;
    scene.render.ambient = 0.0f;
    scene.render.background = BackgroundKind::Transparent;
    scene.render.multipleScattering = false;
    scene.render.specularAntiAliasing = false;
    return scene;
}

// Overrides material 0 of model `model` (creating the override entry on first use).
// The finely tessellated unit sphere under one point light at (2, 3, 4), nothing else lighting
// it (black environment, no IBL, no ambient), 96 × 80 without MSAA on a transparent background.
inline Scene pointLitSphereScene() {
    Scene scene;
    ModelDesc sphere;
    sphere.builtin = "sphere";
    scene.models.push_back(sphere);
    LightDesc light;
    light.position = {2.0f, 3.0f, 4.0f};
    light.color = {1.0f, 0.9f, 0.8f};
    light.intensity = 2.0f;
    light.r0 = 5.0f;
    scene.lights.push_back(light);
    scene.environment.kind = EnvironmentKind::Uniform;
    scene.environment.color = glm::vec3(0.0f);
    scene.camera.mode = CameraMode::LookAt;
    scene.camera.position = {0.0f, 0.5f, 4.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fovDeg = 35.0f;
    scene.render.width = 96;
    scene.render.height = 80;
    scene.render.msaa = 1;
    scene.render.ibl = IblMode::Off;
    scene.render.ambient = 0.0f;
    scene.render.background = BackgroundKind::Transparent;
    return scene;
}

inline MaterialOverride& material0(Scene& scene, size_t model = 0) {
    auto& list = scene.models[model].materials;
    if (list.empty()) {
        list.emplace_back();
        list.back().index = 0;
    }
    return list.back();
}

inline LightDesc pointLight(glm::vec3 position, float intensity = 1.0f, float r0 = 1.0f) {
    LightDesc light;
    light.type = LightType::Point;
    light.position = position;
    light.intensity = intensity;
    light.r0 = r0;
    return light;
}

// The world-space ray through the centre of pixel (x, y).
struct Ray {
    glm::vec3 origin, dir;
};
inline Ray pixelRay(const CameraMatrices& cam, int x, int y, int width, int height) {
    const glm::mat4 inv = glm::inverse(cam.projection * cam.view);
    const glm::vec2 ndc((x + 0.5f) / float(width) * 2.0f - 1.0f, (y + 0.5f) / float(height) * 2.0f - 1.0f);
    const glm::vec4 n = inv * glm::vec4(ndc, 0.0f, 1.0f), f = inv * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 origin = glm::vec3(n) / n.w;
    return {origin, glm::normalize(glm::vec3(f) / f.w - origin)};
}

// Where pixel (x, y)'s centre ray first hits the unit sphere at `center`, if it does.
inline std::optional<glm::vec3> sphereHit(const CameraMatrices& cam, int x, int y, int width, int height,
                                          glm::vec3 center = glm::vec3(0.0f)) {
    const Ray ray = pixelRay(cam, x, y, width, height);
    const glm::vec3 o = ray.origin - center;
    const float b = glm::dot(o, ray.dir), c = glm::dot(o, o) - 1.0f;
    const float disc = b * b - c;
    if (disc <= 0.0f) return std::nullopt;
    return ray.origin + ray.dir * (-b - std::sqrt(disc));
}

// The pixel whose area contains world point p (column, row; rows top to bottom).
inline glm::ivec2 projectToPixel(const CameraMatrices& cam, glm::vec3 p, int width, int height) {
    const glm::vec4 clip = cam.projection * cam.view * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int(std::floor((ndc.x + 1.0f) * 0.5f * float(width))), int(std::floor((ndc.y + 1.0f) * 0.5f * float(height)))};
}

inline glm::vec4 pixel(const Image& image, int x, int y) {
    const float* p = image.at(x, y);
    return {p[0], p[1], p[2], p[3]};
}
inline glm::vec4 centrePixel(const Image& image) { return pixel(image, image.width / 2, image.height / 2); }

inline int coveredPixels(const Image& image, float threshold = 0.0f) {
    int n = 0;
    for (size_t i = 0; i < image.pixelCount(); ++i) n += image.pixels[i * 4 + 3] > threshold;
    return n;
}

inline double sumRgb(const Image& image, int x0, int y0, int x1, int y1) {  // [x0, x1) × [y0, y1)
    double s = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const float* p = image.at(x, y);
            s += double(p[0]) + p[1] + p[2];
        }
    return s;
}

inline float maxRgb(const Image& image) {
    float m = 0.0f;
    for (size_t i = 0; i < image.pixelCount(); ++i)
        m = std::max({m, image.pixels[i * 4], image.pixels[i * 4 + 1], image.pixels[i * 4 + 2]});
    return m;
}

inline Image flippedHorizontally(const Image& image) {
    Image out(image.width, image.height, image.channels);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c) out.at(x, y)[c] = image.at(image.width - 1 - x, y)[c];
    return out;
}

inline bool bitIdentical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin(), [](float x, float y) {
               return std::memcmp(&x, &y, sizeof x) == 0;
           });
}

// A 2×2 quad in the z = 0 plane facing +Z (counter-clockwise seen from +Z), one single-sided
// material "quad" (white, metallic 0, roughness 0.5). With `alphaGradient`, COLOR_0 alpha rises
// linearly from 0 at x = −1 to 1 at x = +1.
inline std::filesystem::path writeQuadGltf(const std::filesystem::path& dir, bool alphaGradient = false) {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    const int nrm = b.floats(std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    const int uv = b.floats(std::vector<glm::vec2>{{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    const int idx = b.scalars(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    std::string attributes = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nrm) +
                             ",\"TEXCOORD_0\":" + std::to_string(uv);
    if (alphaGradient) {
        const int col = b.floats(std::vector<glm::vec4>{{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}});
        attributes += ",\"COLOR_0\":" + std::to_string(col);
    }
    return b.write(dir, alphaGradient ? "quad_alpha.gltf" : "quad.gltf",
                   singlePrimitive("\"attributes\":{" + attributes + "},\"indices\":" + std::to_string(idx) +
                                       ",\"material\":0",
                                   "\"materials\":[{\"name\":\"quad\",\"pbrMetallicRoughness\":"
                                   "{\"metallicFactor\":0,\"roughnessFactor\":0.5}}]"));
}

// A closed, single-sided, left-right asymmetric solid: a box [-1, 0.2]×[-0.8, 0.8]×[-0.5, 0.5]
// with a smaller box [0.2, 1.1]×[0.1, 0.8]×[-0.3, 0.3] on its right. Flat normals, outward
// counter-clockwise faces. Material "solid": base colour (0.8, 0.6, 0.4), roughness 0.5.
inline std::filesystem::path writeAsymmetricSolidGltf(const std::filesystem::path& dir) {
    std::vector<glm::vec3> positions, normals;
    std::vector<uint16_t> indices;
    auto box = [&](glm::vec3 lo, glm::vec3 hi) {
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                glm::vec3 n(0.0f);
                n[axis] = side ? 1.0f : -1.0f;
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // u × v = +axis
                const auto base = uint16_t(positions.size());
                const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                for (const auto& c : corners) {
                    glm::vec3 p;
                    p[axis] = side ? hi[axis] : lo[axis];
                    p[u] = c[0] ? hi[u] : lo[u];
                    p[v] = c[1] ? hi[v] : lo[v];
                    positions.push_back(p);
                    normals.push_back(n);
                }
                // Counter-clockwise around +axis in (u, v); reversed for the −axis face.
                if (side) indices.insert(indices.end(), {base, uint16_t(base + 1), uint16_t(base + 2), base,
                                                         uint16_t(base + 2), uint16_t(base + 3)});
                else indices.insert(indices.end(), {base, uint16_t(base + 2), uint16_t(base + 1), base,
                                                    uint16_t(base + 3), uint16_t(base + 2)});
            }
    };
    box({-1.0f, -0.8f, -0.5f}, {0.2f, 0.8f, 0.5f});
    box({0.2f, 0.1f, -0.3f}, {1.1f, 0.8f, 0.3f});
    GltfBuilder b;
    const int pos = b.floats(positions), nrm = b.floats(normals), idx = b.scalars(indices, kUShort);
    return b.write(dir, "solid.gltf",
                   singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                                       ",\"NORMAL\":" + std::to_string(nrm) + "},\"indices\":" + std::to_string(idx) +
                                       ",\"material\":0",
                                   "\"materials\":[{\"name\":\"solid\",\"pbrMetallicRoughness\":{\"baseColorFactor\":"
                                   "[0.8,0.6,0.4,1],\"metallicFactor\":0,\"roughnessFactor\":0.5}}]"));
}

inline ModelDesc gltfModel(const std::filesystem::path& path, glm::vec3 translation = glm::vec3(0.0f)) {
    ModelDesc desc;
    desc.path = path;
    desc.transform.translation = translation;
    return desc;
}

}  // namespace pbr::test
