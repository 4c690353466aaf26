#version 450
// Depth pass of a shadow layer: the forward pass's vertex layout, placed by the draw's world
// matrix and projected by the layer's light-space matrix. UVs and vertex alpha feed
// shadow_mask.frag for alpha-masked materials.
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
    outUv0 = inUv0;
    outUv1 = inUv1;
    outAlpha = inColor.a;
    gl_Position = layer.lightViewProj * instanceModel * vec4(inPosition, 1.0);
}
