// Cube-map face texel → direction, the Vulkan "Cube Map Face Selection" convention, for the
// shaders and the C++ cube maps (src/environment/cubemap.cpp; it also holds the inverse).
// uv in [0,1]² with u = s_c, v = t_c of the face's table row; faces in layer order +X −X +Y −Y +Z −Z.
#ifndef PBR_CUBE_DIRECTIONS_H
#define PBR_CUBE_DIRECTIONS_H

#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_FN vec3 cubeDirection(int face, vec2 uv) {
    vec2 st = uv * 2.0f - 1.0f;  // s_c/|m_a|, t_c/|m_a| in [-1, 1]
    vec3 d;
    if (face == 0) d = vec3(1.0f, -st.y, -st.x);
    else if (face == 1) d = vec3(-1.0f, -st.y, st.x);
    else if (face == 2) d = vec3(st.x, 1.0f, st.y);
    else if (face == 3) d = vec3(st.x, -1.0f, -st.y);
    else if (face == 4) d = vec3(st.x, -st.y, 1.0f);
    else d = vec3(-st.x, -st.y, -1.0f);
    return normalize(d);
}

PBR_END

#endif
