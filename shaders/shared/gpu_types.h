// Uniform-buffer layouts shared by the shaders and the C++ renderer (std140: vec4/mat4/ivec4
// members only, so C++ and GLSL agree without padding rules; C++ static_asserts the sizes).
#ifndef PBR_GPU_TYPES_H
#define PBR_GPU_TYPES_H

#include "shared/glsl_compat.h"
#include "shared/render_modes.h"

PBR_BEGIN

// Descriptor bindings. Forward pass: set 0 per frame, set 1 per material.
PBR_CONST int kBindingFrameUniforms = 0;
PBR_CONST int kBindingEnvironment = 1;   // radiance cube with mips
PBR_CONST int kBindingPrefiltered = 2;   // split-sum specular cube
PBR_CONST int kBindingBrdfLut = 3;       // split-sum (A, B) table
PBR_CONST int kBindingLights = 4;        // storage buffer of GpuLight, FrameUniforms.modes.z of them
PBR_CONST int kBindingShadowMap = 5;     // depth array, one layer per shadow view (compare sampler)
PBR_CONST int kBindingShadowViews = 6;   // storage buffer of ShadowView, one per layer
PBR_CONST int kBindingBackdrop = 7;      // the opaque scene behind transmissive surfaces, with mips
PBR_CONST int kBindingAmbientOcclusion = 8;  // storage buffer of baked per-vertex AO (pbr.vert)
PBR_CONST int kBindingMaterialUniforms = 0;
PBR_CONST int kBindingMaterialTextures = 1;  // array of kTextureSlotCount
PBR_CONST int kTextureSlotCount = 18;
// IBL pre-computation (compute): source cube and target storage image.
PBR_CONST int kBindingPrefilterSource = 0;
PBR_CONST int kBindingPrefilterTarget = 1;

// Lights per frame (a storage buffer: scene lights plus glTF lights); more is an input error.
PBR_CONST int kMaxLights = 4096;

// Shadow-map layers per frame (six per point light); lights past them cast no shadow.
PBR_CONST int kMaxShadowLayers = 24;

// Light kinds and attenuation models.
PBR_CONST int kLightPoint = 0;
PBR_CONST int kLightDirectional = 1;
PBR_CONST int kLightSpot = 2;
PBR_CONST int kFalloffThesis = 0;   // (r0 / max(r, 1e-4))²
PBR_CONST int kFalloffKhr = 1;      // KHR_lights_punctual: 1/r² with smooth range window

struct GpuLight {
    vec4 positionType;   // xyz world position, w kind (kLight*)
    vec4 directionRange; // xyz direction light travels, w range (0 = infinite)
    vec4 colorR0;        // rgb colour × intensity, w reference distance r0
    vec4 cone;           // x cos(inner), y cos(outer), z falloff model, w first shadow layer (-1: none)
};

// One layer of the shadow map: how a world point projects into it and the world size of a texel.
PBR_CONST int kShadowOrthographic = 0;  // directional lights
PBR_CONST int kShadowPerspective = 1;   // spot lights (one layer) and point lights (six, one per cube face)
struct ShadowView {
    mat4 viewProj;  // world → clip, depth 0..1 (Vulkan)
    vec4 params;    // x kShadow*, y texel size: world units (orthographic) or per unit of clip w,
                    // z 1 on the six layers of a cube (+X −X +Y −Y +Z −Z),
                    // w 1 when the layer sees no part of the scene (its depth pass is skipped)
};

struct FrameUniforms {
    mat4 viewProj;
    mat4 invViewProj;
    vec4 cameraPos;     // xyz
    vec4 env;           // x intensity, y cos(rotation), z sin(rotation), w environment mip count
    vec4 shading;       // x ambient, y IBL samples, z environment face size, w prefiltered mip count
    ivec4 modes;        // x IBL mode, y debug view, z light count, w IBL diffuse on
    ivec4 features;     // x kFeature* bits, y has BRDF table (kBindingBrdfLut holds A, B), zw unused
    vec4 background;    // linear RGBA for a colour background
    vec4 depthRange;    // x near, y far (depth view)
    vec4 shadow;        // x PCF radius in texels, y shadow-map size in texels, zw unused
    vec4 backdrop;      // x mip levels of kBindingBackdrop (0: none bound), y log2 of its larger side
    vec4 sh[9];         // irradiance SH, pre-convolved: E(n)/π = Σ sh[i] Y_i(n)
};

// Material features a forward pipeline is specialised for (pbr.frag's kMaterialFeatures; a draw's
// Draw::materialFeatures): code no material of a draw uses is compiled out — on lavapipe, compiled
// into every pipeline, transmission alone raised a plain scene's peak memory by 120 MB.
PBR_CONST int kMaterialFeatureTransmission = 1;
PBR_CONST int kMaterialFeatureIridescence = 2;
PBR_CONST int kMaterialFeatureParallax = 4;

PBR_CONST int kAlphaOpaque = 0;
PBR_CONST int kAlphaMask = 1;
PBR_CONST int kAlphaBlend = 2;

// Texture slots, in binding order of the material set (src/render/material_uniforms.cpp).
PBR_CONST int kTexBaseColor = 0;
PBR_CONST int kTexMetallicRoughness = 1;
PBR_CONST int kTexNormal = 2;
PBR_CONST int kTexOcclusion = 3;
PBR_CONST int kTexEmissive = 4;
PBR_CONST int kTexClearcoat = 5;           // .r × clearcoat factor
PBR_CONST int kTexClearcoatRoughness = 6;  // .g × clearcoat roughness
PBR_CONST int kTexClearcoatNormal = 7;
PBR_CONST int kTexSheenColor = 8;          // .rgb (sRGB) × sheen colour
PBR_CONST int kTexSheenRoughness = 9;      // .a × sheen roughness
PBR_CONST int kTexSpecular = 10;           // .a × specular factor
PBR_CONST int kTexSpecularColor = 11;      // .rgb (sRGB) × specular colour
PBR_CONST int kTexAnisotropy = 12;         // .rg direction (tangent space, [-1, 1]), .b × strength
PBR_CONST int kTexTransmission = 13;       // .r × transmission factor
PBR_CONST int kTexThickness = 14;          // .g × thickness factor
PBR_CONST int kTexIridescence = 15;        // .r × iridescence factor
PBR_CONST int kTexIridescenceThickness = 16;  // .g: mix(thickness minimum, maximum, g)
PBR_CONST int kTexHeight = 17;             // .r height (heightTexture): 1 surface, 0 deepest

struct MaterialUniforms {
    vec4 baseColorFactor;
    vec4 emissive;        // rgb factor × strength
    vec4 params;          // x metallic, y roughness, z normal scale, w occlusion strength
    vec4 alpha;           // x cutoff, y mode (kAlpha*), z double-sided, w clearcoat normal scale
    ivec4 texCoordA;      // UV set of base colour, metallic-roughness, normal, occlusion
    ivec4 texCoordB;      // x UV set of emissive, y bit mask of present textures, z has tangents
    vec4 specular;        // KHR_materials_specular: rgb colour factor, w factor
    vec4 layers;          // x IOR, y unlit (1; 2: + emissive), z/w clearcoat factor/roughness
    vec4 sheen;           // rgb sheen colour factor, w sheen roughness
    ivec4 texCoordC;      // UV set of clearcoat, clearcoat roughness, clearcoat normal, sheen colour
    ivec4 texCoordD;      // UV set of sheen roughness, specular, specular colour, anisotropy
    vec4 anisotropy;      // KHR_materials_anisotropy: x strength, y cos(rotation), z sin(rotation)
    vec4 transmission;    // x transmission factor, y thickness factor, z 1 / attenuation distance (0: none)
    vec4 attenuation;     // rgb attenuation colour (KHR_materials_volume)
    vec4 iridescence;     // KHR_materials_iridescence: x factor, y film IOR, z/w thickness min/max (nm)
    ivec4 texCoordE;      // UV set of transmission, thickness, iridescence, iridescence thickness
    vec4 parallax;        // x heightScale (UV units; 0: off), y UV set of the height map
    vec4 uvTransform[2 * kTextureSlotCount]; // per slot two rows of the 3x3 KHR_texture_transform matrix
};

PBR_END

#endif
