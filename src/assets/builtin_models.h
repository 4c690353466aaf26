// Models generated in code, so the default scene and analytic tests need no files.
#pragma once

#include <string_view>
#include <vector>
#include <string>

#include "assets/model.h"

namespace pbr {

// A UV sphere of radius 1 at the origin with normals, UVs and tangents.
Primitive makeUvSphere(int segments, int rings);

// `rows` × `cols` unit spheres in the XY plane, spaced 2.5 apart and centred on the origin:
// roughness rises 0→1 along columns (left to right), metallic 0→1 along rows (bottom to top).
Model makeSphereGrid(int rows, int cols, glm::vec3 baseColor, int segments = 32);

// A 2 × 2 square in y = 0 (x, z in [−1, 1]) facing +Y, as `cells` × `cells` quads (small
// triangles keep interpolated positions exact), one grey dielectric material "plane": a floor to
// catch shadows, scaled by the model transform.
Model makeGroundPlane(int cells);

// Names accepted by makeBuiltinModel: "sphere-grid", "sphere", "plane".
std::vector<std::string> builtinModelNames();

// Throws InputError for an unknown name.
Model makeBuiltinModel(std::string_view name);

}  // namespace pbr
