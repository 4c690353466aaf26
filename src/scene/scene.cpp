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
