// Tangent generation for normal mapping, after MikkTSpace (Morten Mikkelsen 2008), without its
// vertex splitting; docs/gltf-support.md lists the differences.
#pragma once

#include <cstdint>
#include <vector>

#include "assets/model.h"

namespace pbr {

// Fills Vertex::tangent of every vertex of a triangle list from the UV set `uvSet` (0 or 1) and
// the vertex normals (which must be set). Tangent xyz points along +U, orthogonal to the normal;
// w = ±1 so that cross(normal, tangent.xyz) * w points along -V, glTF's "up" in texture space.
// Triangles with degenerate UVs contribute nothing; a vertex left without any contribution gets
// an arbitrary unit tangent perpendicular to its normal.
void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices, int uvSet);

// The tangent-space texture a material needs tangents for: its normal map, else its clearcoat's,
// else its anisotropy direction, else its height map (parallax); anisotropy without a texture
// runs along the UV set 0 tangent. nullptr: the material needs no tangent frame.
const TextureSlot* tangentSpaceMap(const Material& m);

// The first tangent-space map among the primitive's materials (its own and its variants').
const TextureSlot* tangentSpaceMap(const Primitive& prim, const std::vector<Material>& materials);

// Generates tangents for the triangle primitives without them whose materials need a frame now
// (a normal or height map given after loading, by a scene material override).
void generateMissingTangents(Model& model);

}  // namespace pbr
