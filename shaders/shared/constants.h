// Mathematical constants shared by the shaders and the C++ code (the only definition of π).
#ifndef PBR_CONSTANTS_H
#define PBR_CONSTANTS_H

#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_CONST float kPi = 3.14159265358979f;

PBR_END

#endif
