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

// Per instance (vertex binding 1, one element per instance: DrawConstants in
// src/render/pipelines.h), so that the instances of one primitive are one instanced draw.
layout(location = 6) in mat4 instanceModel;
layout(location = 10) in mat4 instanceNormalMatrix;  // inverse-transpose of the model's 3x3; [3][3] = sign of
                                                     // det(model); [3][0] = 1: facing decided per vertex

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec2 outUv0;
layout(location = 4) out vec2 outUv1;
layout(location = 5) out vec4 outColor;
layout(location = 6) flat out vec2 outFacing;  // x facing sign, y 1: cull in the fragment shader
// The model's scale, |det|^(1/3) of its 3x3: KHR_materials_volume's thickness is in model units.
layout(location = 7) flat out float outThicknessScale;
layout(location = 8) out float outBakedOcclusion;  // skinned and morphed meshes are not baked

void main() {
    const uint v = uint(gl_VertexIndex);
    vec3 position = inPosition, normal = inNormal, tangent = inTangent.xyz;
    morph(v, position, normal, tangent);
    const mat4 skin = skinMatrix(v);
    const mat3 skinNormal = transpose(inverse(mat3(skin)));
    vec4 world = instanceModel * (skin * vec4(position, 1.0));
    outWorldPos = world.xyz;
    outNormal = mat3(instanceNormalMatrix) * (skinNormal * normal);
    // A blended joint matrix with a negative determinant mirrors the vertex like a negative-scale
    // node: handedness (the bitangent sign) and, for the triangle, which side faces the camera.
    const float skinSign = determinant(mat3(skin)) < 0.0 ? -1.0 : 1.0;
    outTangent = vec4(mat3(instanceModel) * (mat3(skin) * tangent), inTangent.w * instanceNormalMatrix[3][3] * skinSign);
    outUv0 = inUv0;
    outUv1 = inUv1;
    outColor = inColor;
    // Flagged draws (the CPU saw a mirroring joint) are drawn without culling; the fragment
    // shader culls and orients by gl_FrontFacing flipped where the provoking vertex is mirrored.
    outFacing = instanceNormalMatrix[3][0] != 0.0 ? vec2(skinSign, 1.0) : vec2(1.0, 0.0);
    outThicknessScale = pow(abs(determinant(mat3(instanceModel))), 1.0 / 3.0);
    gl_Position = frame.viewProj * world;
    gl_PointSize = 1.0;  // POINTS are 1 px (glTF's recommendation); undefined unless written
    outBakedOcclusion = 1.0;
}
