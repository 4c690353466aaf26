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

// IBL modes (pbr::IblMode).
PBR_CONST int kIblImportance = 0;
PBR_CONST int kIblSplitSum = 1;
PBR_CONST int kIblOff = 2;

PBR_END

#endif
