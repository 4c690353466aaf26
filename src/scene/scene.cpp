#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace pbr {

glm::mat4 Transform::toMatrix() const {
    if (matrix) return *matrix;
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

float effectiveAmbient(const RenderSettings& render) {
    if (render.ambient) return *render.ambient;
    const bool iblDiffuse = render.ibl != IblMode::Off && render.iblDiffuse;
    return iblDiffuse ? 0.0f : kThesisAmbient;
}

void applyQualityPreset(RenderSettings& r, Quality quality) {
    r.quality = quality;
    // The added terms that measured better against Cycles are on; specular anti-aliasing and
    // specular occlusion measured worse on DamagedHelmet and stay opt-in (docs/shading.md).
    const bool thesis = quality == Quality::Thesis;
    r.multipleScattering = r.horizonOcclusion = r.iblDiffuse = r.parallax = !thesis;
    r.specularAntiAliasing = r.specularOcclusion = false;
    // Baked AO measured better against Cycles (docs/shading.md, "Baked ambient occlusion") but costs
    // a bake of ~1 s per 12k vertices on two cores: on in `final` only.
    r.ambientOcclusion = quality == Quality::Final;
    r.ambientOcclusionSamples = 128;
    r.ambientOcclusionDistance = 0.5f;
    r.shadows = !thesis;  // the thesis has no shadows
    r.shadowSoftness = 1.5f;
    switch (quality) {
        case Quality::Draft:
            r.msaa = 1, r.iblSamples = 4, r.prefilterSamples = 32, r.supersample = 1;
            r.shadowMapSize = 512;
            break;
        case Quality::Default:
        case Quality::Thesis:
            r.msaa = 4, r.iblSamples = 16, r.prefilterSamples = 64, r.supersample = 1;
            r.shadowMapSize = 1024;
            break;
        case Quality::Final:
            // 16 shading samples per pixel carry the edges: MSAA adds nothing but time.
            r.msaa = 1, r.iblSamples = 128, r.prefilterSamples = 256, r.supersample = 4;
            r.shadowMapSize = 2048;
            break;
    }
}

Scene defaultScene() {
    Scene scene;
    ModelDesc grid;
    grid.builtin = "sphere-grid";
    scene.models.push_back(grid);
    LightDesc key;
    key.type = LightType::Point;
    key.position = {4.0f, 6.0f, 10.0f};
    key.r0 = 12.0f;  // irradiance ≈ intensity at the grid's distance
    key.intensity = 1.5f;
    scene.lights.push_back(key);
    scene.environment.kind = EnvironmentKind::Studio;
    return scene;
}

}  // namespace pbr
