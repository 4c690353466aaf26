#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(set = 0, binding = kBindingFrameUniforms) uniform Frame { FrameUniforms frame; };
// Baked per-vertex ambient occlusion of every instance (src/render/baked_occlusion_gpu.h).
layout(std430, set = 0, binding = kBindingAmbientOcclusion) readonly buffer BakedOcclusion { float bakedOcclusion[]; };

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
layout(location = 8) out float outBakedOcclusion;

void main() {
    vec4 world = instanceModel * vec4(inPosition, 1.0);
    outWorldPos = world.xyz;
    outNormal = mat3(instanceNormalMatrix) * inNormal;
    // A mirrored transform flips handedness, so the bitangent sign flips with it.
    outTangent = vec4(mat3(instanceModel) * inTangent.xyz, inTangent.w * instanceNormalMatrix[3][3]);
    outUv0 = inUv0;
    outUv1 = inUv1;
    outColor = inColor;
    outFacing = vec2(1.0, 0.0);  // rigid: the pipeline's front face already accounts for mirroring
    outThicknessScale = pow(abs(determinant(mat3(instanceModel))), 1.0 / 3.0);
    gl_Position = frame.viewProj * world;
    // [3][1]: 1 + this instance's first baked value; gl_VertexIndex is the primitive's own index
    // (each primitive has its own vertex buffer, drawn with vertexOffset 0).
    int occlusionBase = int(instanceNormalMatrix[3][1]);
    outBakedOcclusion = occlusionBase > 0 ? bakedOcclusion[occlusionBase - 1 + gl_VertexIndex] : 1.0;
    gl_PointSize = 1.0;  // POINTS are 1 px (glTF's recommendation); undefined unless written
}
