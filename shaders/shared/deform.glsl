// Skinning and morph targets in the vertex shader (src/assets/deform.h is the CPU reference).
// Set 2 of a deformed draw: the pose slice of this draw (bound with a dynamic offset; rewritten
// per frame), the primitive's influences and its morph deltas (uploaded once).
#ifndef PBR_DEFORM_GLSL
#define PBR_DEFORM_GLSL

// pose[0]: x joint count, y morph target count, z vertex count, w influence sets (0..2), as uint
// bits; then ceil(targets / 4) vec4 of weights; then 4 vec4 (columns) per joint matrix.
layout(std430, set = 2, binding = 0) readonly buffer Pose { vec4 pose[]; };
// Per vertex: joints of set 0 and 1, then weights of set 0 and 1.
struct Influences {
    uvec4 joints0;
    uvec4 joints1;
    vec4 weights0;
    vec4 weights1;
};
layout(std430, set = 2, binding = 1) readonly buffer Skin { Influences influences[]; };
// Per target, per vertex: position, normal, tangent deltas (xyz).
layout(std430, set = 2, binding = 2) readonly buffer Morph { vec4 deltas[]; };

uvec4 poseInfo() { return floatBitsToUint(pose[0]); }

float morphWeight(uint t) { return pose[1 + t / 4u][t % 4u]; }

// Adds the weighted morph deltas of vertex v to position, normal and tangent.
void morph(uint v, inout vec3 position, inout vec3 normal, inout vec3 tangent) {
    const uvec4 info = poseInfo();
    for (uint t = 0u; t < info.y; ++t) {
        const float w = morphWeight(t);
        if (w == 0.0) continue;
        const uint base = (t * info.z + v) * 3u;
        position += w * deltas[base].xyz;
        normal += w * deltas[base + 1u].xyz;
        tangent += w * deltas[base + 2u].xyz;
    }
}

mat4 jointMatrix(uint j) {
    const uint base = 1u + (poseInfo().y + 3u) / 4u + 4u * j;
    return mat4(pose[base], pose[base + 1u], pose[base + 2u], pose[base + 3u]);
}

// Σ w_i J[j_i] over the vertex's influences (the loader made the weights sum to 1); the identity
// when the draw is not skinned or the vertex's weights are all 0 (its rest position).
mat4 skinMatrix(uint v) {
    const uvec4 info = poseInfo();
    if (info.x == 0u || info.w == 0u) return mat4(1.0);
    const Influences inf = influences[v];
    mat4 m = mat4(0.0);
    bool weighted = false;
    for (int c = 0; c < 4; ++c)
        if (inf.weights0[c] != 0.0) {
            m += inf.weights0[c] * jointMatrix(inf.joints0[c]);
            weighted = true;
        }
    if (info.w > 1u)
        for (int c = 0; c < 4; ++c)
            if (inf.weights1[c] != 0.0) {
                m += inf.weights1[c] * jointMatrix(inf.joints1[c]);
                weighted = true;
            }
    return weighted ? m : mat4(1.0);
}

#endif
