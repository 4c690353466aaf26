// KHR_materials_iridescence: the Fresnel reflectance of a thin dielectric film over the base
// (Belcour & Barla 2017, "A Practical Extension to Microfacet Theory for the Modeling of Varying
// Iridescence"), in the approximation the extension's specification gives and the Khronos Sample
// Viewer uses: Schlick reflectances at both interfaces, phase shifts of 0 or π, and the spectral
// integration done analytically in Fourier space (Gaussian fits of the CIE 1931 sensitivities,
// the Airy series cut after its second harmonic). Written once for GLSL and C++ (docs/shading.md).
#ifndef PBR_IRIDESCENCE_H
#define PBR_IRIDESCENCE_H

#include "shared/material_layers.h"

PBR_BEGIN

// Below this thickness (nm) the film fades into the bare base, which it equals at 0 (the
// extension: thickness 0 is no film). The Sample Viewer fades the film's IOR over the same range.
PBR_CONST float kFilmFadeThickness = 30.0f;

// Schlick's reflectance of one interface with F0 = f0 and f90 = 1 (pbrender's fresnelWeight).
PBR_FN float filmInterfaceReflectance(float f0, float cosTheta) {
    return f0 + (1.0f - f0) * fresnelWeight(cosTheta);
}
PBR_FN vec3 filmInterfaceReflectance(vec3 f0, float cosTheta) {
    return f0 + (vec3(1.0f) - f0) * fresnelWeight(cosTheta);
}

// Normal-incidence reflectance between media of IOR a and b.
PBR_FN float interfaceF0(float a, float b) {
    float r = (a - b) / (a + b);
    return r * r;
}

// The IOR (against air) of a base of normal-incidence reflectance f0, per channel.
PBR_FN vec3 baseIorFromF0(vec3 f0) {
    vec3 s = sqrt(clamp(f0, vec3(0.0f), vec3(0.9999f)));
    return (vec3(1.0f) + s) / (vec3(1.0f) - s);
}

// The film's two interfaces for light arriving at cos θ1 from outside: reflectances, the optical
// path difference of one round trip in the film (nm) and the phase of one round trip's extra
// reflections. `totalReflection` where no light enters the film.
struct ThinFilm {
    float R12;   // outside → film
    float T121;  // through the first interface and back: 1 − R12
    vec3 R23;    // film → base, per channel
    float opd;   // 2 η_film d cos θ2
    vec3 phase;  // φ21 + φ23, each 0 or π (π where light reflects off a less dense medium)
    bool totalReflection;
};

PBR_FN ThinFilm thinFilmInterfaces(float outsideIor, float filmIor, float cosTheta1,
                                   float thickness, vec3 baseF0) {
    ThinFilm f;
    float ratio = outsideIor / filmIor;
    float cos2Sq = 1.0f - ratio * ratio * (1.0f - cosTheta1 * cosTheta1);  // Snell
    f.totalReflection = cos2Sq < 0.0f;
    float cosTheta2 = sqrt(max(cos2Sq, 0.0f));
    f.R12 = filmInterfaceReflectance(interfaceF0(filmIor, outsideIor), cosTheta1);
    f.T121 = 1.0f - f.R12;
    vec3 baseIor = baseIorFromF0(baseF0);
    vec3 r1 = (baseIor - vec3(filmIor)) / (baseIor + vec3(filmIor));
    f.R23 = filmInterfaceReflectance(r1 * r1, cosTheta2);
    f.opd = 2.0f * filmIor * thickness * cosTheta2;
    // A reflection back into a denser medium shifts the phase by π; φ21 = π − φ12.
    float phi12 = filmIor < outsideIor ? kPi : 0.0f;
    vec3 phi23 =
        kPi * (vec3(1.0f) - step(vec3(filmIor), baseIor));  // π where the base is less dense
    f.phase = vec3(kPi - phi12) + phi23;
    return f;
}

// ∫ cos(2π·opd/λ + shift) against each CIE 1931 colour-matching function, normalised by ∫ȳ and
// taken to linear Rec.709: Belcour & Barla's Gaussian fits in frequency (as the extension gives
// them; opd in nm). At opd 0 and shift 0 each channel is white's, close to 1.
PBR_FN vec3 filmSensitivity(float opd, vec3 shift) {
    float phase = 2.0f * kPi * opd * 1.0e-9f;
    vec3 amplitude = vec3(5.4856e-13f, 4.4201e-13f, 5.2481e-13f);
    vec3 centre = vec3(1.6810e+06f, 1.7953e+06f, 2.2084e+06f);
    vec3 variance = vec3(4.3278e+09f, 9.3046e+09f, 6.6121e+09f);
    vec3 xyz = amplitude * sqrt(2.0f * kPi * variance) * cos(centre * phase + shift) *
               exp(-phase * phase * variance);
    xyz.x += 9.7470e-14f * sqrt(2.0f * kPi * 4.5282e+09f) * cos(2.2399e+06f * phase + shift.x) *
             exp(-4.5282e+09f * phase * phase);
    xyz /= 1.0685e-7f;
    return vec3(dot(vec3(3.2404542f, -1.5371385f, -0.4985314f), xyz),
                dot(vec3(-0.9692660f, 1.8760108f, 0.0415560f), xyz),
                dot(vec3(0.0556434f, -0.2040259f, 1.0572252f), xyz));
}

// The film's reflectance integrated over the visible spectrum: the Airy series' mean (m = 0) plus
// its first two harmonics through the sensitivity. Not clamped.
PBR_FN vec3 filmSpectralReflectance(ThinFilm f) {
    if (f.totalReflection) return vec3(1.0f);
    vec3 R123 = clamp(f.R12 * f.R23, vec3(1e-5f), vec3(0.9999f));
    vec3 r123 = sqrt(R123);
    vec3 Rs = f.T121 * f.T121 * f.R23 / (vec3(1.0f) - R123);
    vec3 I = vec3(f.R12) + Rs;
    vec3 Cm = Rs - vec3(f.T121);
    for (int m = 1; m <= 2; ++m) {
        Cm *= r123;
        I += Cm * 2.0f * filmSensitivity(float(m) * f.opd, float(m) * f.phase);
    }
    return I;
}

// The iridescent Fresnel F_film at cos θ (the view's n·v) of a film of IOR `filmIor` and
// `thickness` nm over a base of Fresnel (baseF0, baseF90), in air. Clamped to [0, 1]: the
// spectrum → Rec.709 step can leave the gamut on either side. Thickness 0 is the bare base's
// F_SchlickSG exactly.
PBR_FN vec3 iridescentFresnel(float filmIor, float cosTheta, float thickness, vec3 baseF0,
                              vec3 baseF90) {
    vec3 bare = F_SchlickSG(baseF0, baseF90, cosTheta);
    if (thickness <= 0.0f) return bare;
    vec3 film = clamp(
        filmSpectralReflectance(thinFilmInterfaces(1.0f, filmIor, cosTheta, thickness, baseF0)),
        vec3(0.0f), vec3(1.0f));
    return mix(bare, film, smoothstep(0.0f, kFilmFadeThickness, thickness));
}

PBR_END

#endif
