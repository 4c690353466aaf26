// Debug-view and IBL-mode codes: the one definition behind pbr::DebugView and pbr::IblMode
// (src/scene/scene.h) and the shaders.
#ifndef PBR_RENDER_MODES_H
#define PBR_RENDER_MODES_H

#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_CONST int kViewFinal = 0;
PBR_CONST int kViewBaseColor = 1;
PBR_CONST int kViewNormal = 2;
PBR_CONST int kViewTangent = 3;
PBR_CONST int kViewUv0 = 4;
PBR_CONST int kViewMetallic = 5;
PBR_CONST int kViewRoughness = 6;
PBR_CONST int kViewOcclusion = 7;
PBR_CONST int kViewEmissive = 8;
PBR_CONST int kViewFresnel = 9;
PBR_CONST int kViewDistribution = 10;
PBR_CONST int kViewGeometry = 11;
PBR_CONST int kViewDiffuse = 12;
PBR_CONST int kViewSpecular = 13;
PBR_CONST int kViewDirect = 14;
PBR_CONST int kViewIbl = 15;
PBR_CONST int kViewAmbient = 16;
PBR_CONST int kViewDepth = 17;
PBR_CONST int kViewSpecularOcclusion = 18;  // specular occlusion × horizon occlusion
PBR_CONST int kViewEnergyCompensation = 19;  // multiple-scattering factor − 1, per channel
PBR_CONST int kViewAaRoughness = 20;         // roughness after specular anti-aliasing
PBR_CONST int kViewShadow = 21;              // shadow-map visibility of the first light
PBR_CONST int kViewClearcoat = 22;           // KHR_materials_clearcoat: the coat's reflection
PBR_CONST int kViewSheen = 23;               // KHR_materials_sheen: the sheen's reflection
PBR_CONST int kViewAnisotropy = 24;          // KHR_materials_anisotropy: the direction (world), t·0.5 + 0.5
PBR_CONST int kViewTransmission = 25;        // KHR_materials_transmission: the light through the surface
PBR_CONST int kViewAmbientOcclusion = 26;    // the baked per-vertex ambient occlusion (1 where none)
PBR_CONST int kViewIridescence = 27;         // KHR_materials_iridescence: the film's Fresnel at n·v
PBR_CONST int kViewParallax = 28;            // rg UV offset / heightScale · ½ + ½, b hit depth

// Shading features (FrameUniforms.features.x bits): each term beyond the thesis's pipeline can be
// switched off, so the thesis stays reproducible exactly (docs/shading.md).
PBR_CONST int kFeatureMultipleScattering = 1;
PBR_CONST int kFeatureSpecularAntiAliasing = 2;
PBR_CONST int kFeatureSpecularOcclusion = 4;
PBR_CONST int kFeatureHorizonOcclusion = 8;
PBR_CONST int kFeatureAmbientOcclusion = 16;
PBR_CONST int kFeatureParallax = 32;  // parallax occlusion mapping of materials with a height map

// IBL modes (pbr::IblMode).
PBR_CONST int kIblImportance = 0;
PBR_CONST int kIblSplitSum = 1;
PBR_CONST int kIblOff = 2;

PBR_END

#endif
