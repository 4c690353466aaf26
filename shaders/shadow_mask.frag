#version 450
#extension GL_GOOGLE_include_directive : require
// Alpha-masked materials in a shadow layer: texels below the cutoff cast no shadow, as they draw
// nothing in the forward pass (same coverage rule as pbr.frag).
#include "shared/gpu_types.h"

layout(location = 0) in vec2 inUv0;
layout(location = 1) in vec2 inUv1;
layout(location = 2) in float inAlpha;

layout(set = 1, binding = kBindingMaterialUniforms) uniform Material { MaterialUniforms material; };
layout(set = 1, binding = kBindingMaterialTextures) uniform sampler2D textures[kTextureSlotCount];

void main() {
    float alpha = material.baseColorFactor.a * inAlpha;
    if ((material.texCoordB.y & (1 << kTexBaseColor)) != 0) {
        vec2 uv = material.texCoordA.x == 1 ? inUv1 : inUv0;
        vec4 r0 = material.uvTransform[kTexBaseColor * 2], r1 = material.uvTransform[kTexBaseColor * 2 + 1];
        alpha *= texture(textures[kTexBaseColor], vec2(dot(r0.xyz, vec3(uv, 1.0)), dot(r1.xyz, vec3(uv, 1.0)))).a;
    }
    if (alpha < material.alpha.x) discard;
}
