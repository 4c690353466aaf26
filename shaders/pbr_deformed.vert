#version 450
// pbr.vert for skinned and morphed draws: the vertex is morphed and skinned (shared/deform.glsl)
// before the draw's model matrix, which for a skinned mesh is only the scene's model transform.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"
#include "shared/deform.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(set = 0, binding = kBindingFrameUniforms) uniform Frame { FrameUniforms frame; };

layout(push_constant) uniform Draw {
    mat4 model;
    mat4 normalMatrix;  // inverse-transpose of model's 3x3; w of column 3 = sign of det(model);
                        // x of column 3 = 1: some joint matrix mirrors (facing decided per vertex)
} draw;

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec2 outUv0;
layout(location = 4) out vec2 outUv1;
layout(location = 5) out vec4 outColor;
layout(location = 6) flat out vec2 outFacing;  // x facing sign, y 1: cull in the fragment shader

void main() {
    const uint v = uint(gl_VertexIndex);
    vec3 position = inPosition, normal = inNormal, tangent = inTangent.xyz;
    morph(v, position, normal, tangent);
    const mat4 skin = skinMatrix(v);
    const mat3 skinNormal = transpose(inverse(mat3(skin)));
    vec4 world = draw.model * (skin * vec4(position, 1.0));
    outWorldPos = world.xyz;
    outNormal = mat3(draw.normalMatrix) * (skinNormal * normal);
    // A blended joint matrix with a negative determinant mirrors the vertex like a negative-scale
    // node: handedness (the bitangent sign) and, for the triangle, which side faces the camera.
    const float skinSign = determinant(mat3(skin)) < 0.0 ? -1.0 : 1.0;
    outTangent = vec4(mat3(draw.model) * (mat3(skin) * tangent), inTangent.w * draw.normalMatrix[3][3] * skinSign);
    outUv0 = inUv0;
    outUv1 = inUv1;
    outColor = inColor;
    // Flagged draws (the CPU saw a mirroring joint) are drawn without culling; the fragment
    // shader culls and orients by gl_FrontFacing flipped where the provoking vertex is mirrored.
    outFacing = draw.normalMatrix[3][0] != 0.0 ? vec2(skinSign, 1.0) : vec2(1.0, 0.0);
    gl_Position = frame.viewProj * world;
    gl_PointSize = 1.0;  // POINTS are 1 px (glTF's recommendation); undefined unless written
}
