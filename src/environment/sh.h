// Nine-coefficient spherical harmonics of environment radiance, and diffuse irradiance from them
// (Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance Environment Maps").
#pragma once

#include <glm/glm.hpp>

namespace pbr {

struct Cubemap;

// coeffs[i] = L_lm = ∫ L(ω) Y_lm(ω) dω, the projection of RADIANCE (not yet convolved), in the
// order and real basis of shaders/shared/sh9.h (shared with the shader's lookup). For uniform
// radiance L: coeffs[0] = 2√π·L, rest 0.
struct ShIrradiance {
    glm::vec3 coeffs[9];
};

// The 9 basis values at unit direction d, in the order above.
void shBasis(glm::vec3 d, float out[9]);

// Projects one mip level, each texel weighted by its exact solid angle (texelSolidAngle).
ShIrradiance projectSh9(const Cubemap& cube, int level);

// E(n)/π, the outgoing radiance of a white Lambertian surface with normal n: Σ (Â_l/π)·L_lm·Y_lm(n)
// with Â_l/π = shCosineBand (1, 2/3, 1/4 for l = 0, 1, 2), clamped at 0 (the truncation can ring
// below zero).
// For uniform radiance L this is L.
glm::vec3 shIrradiance(const ShIrradiance& sh, glm::vec3 n);

}  // namespace pbr
