#version 450
// shadow.vert for skinned and morphed draws: deformed exactly as pbr_deformed.vert deforms them,
// so shadows match what the camera sees.
#extension GL_GOOGLE_include_directive : require
#include "shared/deform.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(location = 6) in mat4 instanceModel;  // per instance (vertex binding 1)

layout(push_constant) uniform Layer {
    mat4 lightViewProj;
} layer;

layout(location = 0) out vec2 outUv0;
layout(location = 1) out vec2 outUv1;
layout(location = 2) out float outAlpha;

void main() {
    const uint v = uint(gl_VertexIndex);
    vec3 position = inPosition, normal = vec3(0.0), tangent = vec3(0.0);
    morph(v, position, normal, tangent);
    outUv0 = inUv0;
    outUv1 = inUv1;
    outAlpha = inColor.a;
    gl_Position = layer.lightViewProj * instanceModel * (skinMatrix(v) * vec4(position, 1.0));
}
