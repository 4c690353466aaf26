// Test oracles for pbrender's BRDF, written from the formulas in docs/shading.md in double
// precision and NOT from shaders/shared/brdf.h, so an error in the shader's code is not mirrored
// here. Header-only; used by the shading and render tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace pbr::reference {

inline constexpr double kPi = 3.14159265358979323846;

// Schlick's (1 − x)⁵ in Karis's spherical-Gaussian form (thesis eq. 2.9).
inline double fresnelWeight(double VoH) { return std::exp2((-5.55473 * VoH - 6.98316) * VoH); }
inline double fresnel(double f0, double VoH) { return f0 + (1.0 - f0) * fresnelWeight(VoH); }

// GGX / Trowbridge-Reitz with α = roughness² (thesis eq. 2.11).
inline double ggx(double NoH, double alpha) {
    const double a2 = alpha * alpha, d = NoH * NoH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Schlick-GGX masking (eq. 2.14) and the two remappings of eq. 2.15.
inline double smithG1(double NoX, double k) { return NoX / (NoX * (1.0 - k) + k); }
inline double kPunctual(double roughness) { return (roughness + 1.0) * (roughness + 1.0) / 8.0; }
inline double kIbl(double alpha) { return alpha / 2.0; }

// The Fresnel-coupled Lambert lobe of docs/shading.md: (1 − F0)(1 − metallic)·baseColor/π ·
// (1 − w(n·l))(1 − w(n·v)) / (1 − K), K = 2∫₀¹ w(μ) μ dμ, integrated here (not the shader's
// constant).
inline double diffuseFresnelNorm() {
    static const double norm = [] {
        constexpr int kSteps = 200000;
        double k = 0.0;
        for (int i = 0; i < kSteps; ++i) {
            const double mu = (i + 0.5) / kSteps;
            k += fresnelWeight(mu) * mu;
        }
        return 1.0 - 2.0 * k / kSteps;
    }();
    return norm;
}

inline glm::dvec3 diffuseBrdf(glm::dvec3 baseColor, double metallic, double NoL, double NoV) {
    const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), baseColor, metallic);
    const double w = (1.0 - fresnelWeight(NoL)) * (1.0 - fresnelWeight(NoV)) / diffuseFresnelNorm();
    return (glm::dvec3(1.0) - f0) * (1.0 - metallic) * baseColor * (w / kPi);
}

// Cook-Torrance F·D·G/(4(n·l)(n·v)) for a punctual light (k = (r + 1)²/8).
inline glm::dvec3 specularBrdf(glm::dvec3 n, glm::dvec3 l, glm::dvec3 v, glm::dvec3 baseColor, double metallic,
                               double roughness) {
    const glm::dvec3 h = glm::normalize(l + v);
    const double NoL = glm::dot(n, l), NoV = glm::dot(n, v), NoH = glm::dot(n, h), VoH = glm::dot(v, h);
    const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), baseColor, metallic);
    const glm::dvec3 F = f0 + (glm::dvec3(1.0) - f0) * fresnelWeight(VoH);
    const double k = kPunctual(roughness);
    const double D = ggx(NoH, roughness * roughness);
    return F * (D * smithG1(NoL, k) * smithG1(NoV, k) / (4.0 * NoL * NoV));
}

// cos θ_h of GGX half vectors from the inverse CDF of D(h)(n·h): ξ ↦ √((1 − ξ)/(1 + (α² − 1)ξ)).
inline double ggxCosTheta(double xi, double alpha) {
    return std::sqrt((1.0 - xi) / (1.0 + (alpha * alpha - 1.0) * xi));
}

// Directional albedo of the specular lobe with the IBL k, split as F0·A + B (Karis 2013):
// ∫ F·D·G/(4(n·l)(n·v)) (n·l) dω. Midpoint rule over the half-vector measure D(h)(n·h) (θ_h from
// the inverse CDF, φ uniform), on which the integrand is F·G·(v·h)/((n·h)(n·v)).
struct SpecularAlbedo {
    double a = 0.0, b = 0.0;
};

inline SpecularAlbedo specularAlbedo(double NoV, double roughness, int steps = 256) {
    const double alpha = std::max(roughness * roughness, 1e-4);  // the shaders' clamp
    const double k = kIbl(alpha);
    NoV = std::max(NoV, 1e-4);
    const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - NoV * NoV)), 0.0, NoV);
    SpecularAlbedo out;
    for (int j = 0; j < steps; ++j) {
        const double cosTheta = ggxCosTheta((j + 0.5) / steps, alpha);
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
        for (int i = 0; i < steps; ++i) {
            const double phi = 2.0 * kPi * (i + 0.5) / steps;
            const glm::dvec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            const double VoH = glm::dot(v, h);
            if (VoH <= 0.0) continue;
            const double NoL = 2.0 * VoH * h.z - v.z;
            if (NoL <= 0.0) continue;
            const double gvis = smithG1(NoL, k) * smithG1(NoV, k) * VoH / (h.z * NoV);
            const double w = fresnelWeight(VoH);
            out.a += (1.0 - w) * gvis;
            out.b += w * gvis;
        }
    }
    out.a /= double(steps) * steps;
    out.b /= double(steps) * steps;
    return out;
}

// Kulla-Conty / Fdez-Agüera multiple-scattering compensation of the specular lobe: 1 + F0(1/Ess − 1)
// with Ess = A + B integrated here (the shader reads its BRDF table).
inline glm::dvec3 energyCompensation(glm::dvec3 baseColor, double metallic, double NoV, double roughness) {
    const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), baseColor, metallic);
    const SpecularAlbedo ab = specularAlbedo(NoV, roughness, 128);
    return glm::dvec3(1.0) + f0 * (1.0 / (ab.a + ab.b) - 1.0);
}

// Split-sum prefiltering of a LINEAR environment L(d) = c + b·d (Karis: n = v = r, samples of the
// GGX lobe weighted by n·l): by symmetry about n the result is c + s(α)·(b·n), with
// s = E[(n·l)²·1(n·l > 0)] / E[(n·l)·1(n·l > 0)] over half vectors h ~ D(h)(n·h), n·l = 2(n·h)² − 1.
inline double prefilterLinearScale(double roughness, int steps = 100000) {
    if (roughness <= 0.0) return 1.0;
    const double alpha = roughness * roughness;
    double num = 0.0, den = 0.0;
    for (int j = 0; j < steps; ++j) {
        const double c = ggxCosTheta((j + 0.5) / steps, alpha);
        const double NoL = 2.0 * c * c - 1.0;
        if (NoL <= 0.0) continue;
        num += NoL * NoL;
        den += NoL;
    }
    return num / den;
}

// KHR_materials_sheen as docs/shading.md ("Material layers") states it: the Charlie distribution
// (2 + 1/α) sin^(1/α)θ_h / 2π with α = max(roughness, 0.07)², Neubelt's visibility
// 1/(4(n·l + n·v − (n·l)(n·v))), and its directional albedo ∫ D·V (n·l) dω over l by the midpoint
// rule in (θ_l, φ_l) (φ over [0, π]: symmetric about the plane of n and v).
inline double sheenAlbedo(double NoV, double sheenRoughness, int thetaSteps = 256, int phiSteps = 128) {
    const double r = std::max(sheenRoughness, 0.07), alpha = r * r;
    NoV = std::max(NoV, 1e-4);
    const glm::dvec3 v(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    const double dTheta = 0.5 * kPi / thetaSteps, dPhi = kPi / phiSteps;
    double sum = 0.0;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            const glm::dvec3 l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            const double NoH = glm::normalize(l + v).z, NoL = l.z;
            const double D = (2.0 + 1.0 / alpha) * std::pow(std::max(1.0 - NoH * NoH, 0.0), 0.5 / alpha) / (2.0 * kPi);
            const double V = 1.0 / (4.0 * (NoL + NoV - NoL * NoV));
            sum += D * V * NoL * std::sin(theta);
        }
    }
    return 2.0 * sum * dTheta * dPhi;
}

// A table of f(n·v) at n·v = i / (size − 1), read with linear interpolation.
struct NoVTable {
    std::vector<double> values;
    template <class F>
    NoVTable(F f, int size = 65) {
        for (int i = 0; i < size; ++i) values.push_back(f(std::max(double(i) / (size - 1), 1e-3)));
    }
    double operator()(double NoV) const {
        const double x = std::clamp(NoV, 0.0, 1.0) * double(values.size() - 1);
        const size_t i = std::min(size_t(x), values.size() - 2);
        return values[i] + (values[i + 1] - values[i]) * (x - double(i));
    }
};

}  // namespace pbr::reference
