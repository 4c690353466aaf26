// A small animated glTF for the animation tests: a unit triangle on node 1, the child of node 0.
//   node 0 translation, LINEAR: t = 0 → (0,0,0), t = 1 → (2,0,0)
//   node 1 rotation, STEP:      t = 0 → identity, t = 0.5 → 90° about +Y
//   node 1 scale, CUBICSPLINE:  t = 0 → 1 (tangents 0), t = 1 → 3 (tangents 0)
// Animation "move" holds the translation, "turn" the rotation and the scale.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "assets/gltf_builder.h"

namespace pbr::test {

inline std::filesystem::path writeAnimatedTriangle(const std::string& name = "animated.gltf") {
    GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int t2 = b.scalars(std::vector<float>{0.0f, 1.0f}, kFloat);
    const int tHalf = b.scalars(std::vector<float>{0.0f, 0.5f}, kFloat);
    const int moves = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}});
    const float s = 0.70710678f;
    const int turns = b.floats(std::vector<glm::vec4>{{0, 0, 0, 1}, {0, s, 0, s}});
    // CUBICSPLINE: (in-tangent, value, out-tangent) per key.
    const int scales = b.floats(
        std::vector<glm::vec3>{{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {0, 0, 0}, {3, 3, 3}, {0, 0, 0}});
    const std::string members =
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
        "}}]}],"
        "\"nodes\":[{\"name\":\"root\",\"children\":[1]},{\"name\":\"tri\",\"mesh\":0}],"
        "\"scenes\":[{\"nodes\":[0]}],\"scene\":0,"
        "\"animations\":["
        "{\"name\":\"move\",\"samplers\":[{\"input\":" +
        std::to_string(t2) + ",\"output\":" + std::to_string(moves) +
        "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}}]},"
        "{\"name\":\"turn\",\"samplers\":[{\"input\":" +
        std::to_string(tHalf) + ",\"output\":" + std::to_string(turns) +
        ",\"interpolation\":\"STEP\"},{\"input\":" + std::to_string(t2) +
        ",\"output\":" + std::to_string(scales) +
        ",\"interpolation\":\"CUBICSPLINE\"}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":1,"
        "\"path\":\"rotation\"}},"
        "{\"sampler\":1,\"target\":{\"node\":1,\"path\":\"scale\"}}]}]";
    return b.write(testDir(), name, members);
}

}  // namespace pbr::test
