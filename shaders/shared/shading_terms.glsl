// The terms pbrender adds to the thesis's pipeline, each switchable (FrameUniforms.features,
// docs/shading.md). GLSL only: they use screen-space derivatives and textures.
#ifndef PBR_SHADING_TERMS_GLSL
#define PBR_SHADING_TERMS_GLSL

// Specular anti-aliasing (Tokuyoshi & Kaplanyan 2019, as Filament): a pixel covers a range of
// normals; widening α² by their screen-space variance makes one shading sample closer to the
// footprint's average and stops highlights from sparkling on curved, distant geometry.
float geometricAaAlpha2(vec3 geometricNormal, float alpha2) {
    vec3 du = dFdx(geometricNormal), dv = dFdy(geometricNormal);
    float variance = 0.25 * (dot(du, du) + dot(dv, dv));
    return clamp(alpha2 + min(2.0 * variance, 0.18), 0.0, 1.0);
}

// Toksvig 2004: a mip-filtered normal map texel averages unit normals, so its length |t| < 1
// measures their spread, σ² ≈ (1 − |t|)/|t|. 0.01 is allowed for 8-bit quantisation (a unit normal
// stored in 8 bits decodes to a length within ±0.007 of 1), so mip 0 of a sharp map adds nothing.
float toksvigAlpha2(float alpha2, float meanNormalLength) {
    float len = max(meanNormalLength, 1e-3);
    return clamp(alpha2 + max((1.0 - len) / len - 0.01, 0.0), 0.0, 1.0);
}

// Multiple-scattering energy compensation (material_layers.h) with Ess = A + B from the split-sum
// table.
vec3 energyCompensation(sampler2D brdfTable, vec3 f0, float NoV, float roughness) {
    vec2 ab = texture(brdfTable, vec2(NoV, roughness)).rg;
    return energyCompensation(f0, ab.x + ab.y);
}

// Specular occlusion from ambient occlusion (Lagarde & de Rousiers 2014, "Moving Frostbite to
// PBR"): a cone of visibility ao narrows the specular lobe's visible part more at grazing views
// and for smooth surfaces. `alpha` = roughness². ao = 1 gives 1.
float specularOcclusion(float NoV, float ao, float alpha) {
    return clamp(pow(NoV + ao, exp2(-16.0 * alpha - 1.0)) - 1.0 + ao, 0.0, 1.0);
}

// Horizon occlusion for normal maps (as Filament): a mirror direction r bent below the geometric
// surface would see the inside of the object, so its environment light fades out.
float horizonOcclusion(vec3 r, vec3 geometricNormal) {
    float h = min(1.0 + dot(r, geometricNormal), 1.0);
    return h * h;
}

#endif
