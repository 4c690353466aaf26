// How a pbr::Material reaches the forward shader: its texture slots in binding order (with how
// each decodes its texels) and its packed MaterialUniforms (shaders/shared/gpu_types.h).
#pragma once

#include <array>

#include "assets/model.h"
#include "shared/gpu_types.h"

namespace pbr {

// How a texture's 8-bit texels are decoded: colour (sRGB), data, or unit vectors (normal maps,
// renormalised before their mips are built).
enum class TexelEncoding { Srgb, Linear, UnitVector };

struct MaterialTexture {
    const TextureSlot* slot;
    TexelEncoding encoding;
};

// The material's texture slots in binding order: index = the shader's kTex* constant.
std::array<MaterialTexture, shader::kTextureSlotCount> materialTextures(const Material& m);

// `lit` false: a point or line primitive without normals, drawn as base colour + emissive
// (layers.y = 2; KHR_materials_unlit is 1).
shader::MaterialUniforms materialUniforms(const Material& m, bool hasTangents, bool lit = true);

// The shader::kMaterialFeature* bits of what the material's draws of `topology` need compiled
// into pbr.frag (Pipelines::forward). Transmission applies to triangles only (points and lines
// are drawn opaque); an unlit material needs none.
int materialFeatures(const Material& m, Topology topology);

}  // namespace pbr
