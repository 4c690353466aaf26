// Lets the headers in shaders/shared/ compile as GLSL and as C++ (GLM mirrors GLSL's types and
// functions). Rules for shared headers: `f` suffix on float literals, no out/inout parameters, no
// layout or stage declarations, every function marked PBR_FN.
#ifndef PBR_GLSL_COMPAT_H
#define PBR_GLSL_COMPAT_H

#ifdef __cplusplus
#include <cmath>
#include <glm/glm.hpp>
#define PBR_FN inline
#define PBR_CONST constexpr
namespace pbr::shader {
using glm::clamp; using glm::dot; using glm::exp2; using glm::max; using glm::min; using glm::mix;
using glm::normalize; using glm::sqrt; using glm::cross; using glm::abs; using glm::pow;
using glm::cos; using glm::sin; using glm::log2; using glm::exp; using glm::step; using glm::smoothstep;
using glm::refract;
using glm::vec2; using glm::vec3; using glm::vec4; using glm::mat3; using glm::mat4;
using glm::ivec4; using glm::uvec4; using uint = unsigned int;
PBR_FN float fract(float x) { return x - std::floor(x); }
}  // namespace pbr::shader
#define PBR_BEGIN namespace pbr::shader {
#define PBR_END }
#else
#define PBR_FN
#define PBR_CONST const
#define PBR_BEGIN
#define PBR_END
#endif

#endif
