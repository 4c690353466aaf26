#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"
#include "shared/brdf.h"
#include "shared/ibl.glsl"
#include "shared/iridescence.h"
#include "shared/material_layers.h"
#include "shared/shading_terms.glsl"
#include "shared/transmission.h"

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;
layout(location = 6) flat in vec2 inFacing;  // x facing sign (skinned mirroring), y 1: cull here
layout(location = 7) flat in float inThicknessScale;
layout(location = 8) in float inBakedOcclusion;  // baked per-vertex ambient occlusion (1: none)

layout(set = 0, binding = kBindingFrameUniforms) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = kBindingEnvironment) uniform samplerCube environmentMap;
layout(set = 0, binding = kBindingPrefiltered) uniform samplerCube prefilteredMap;
layout(set = 0, binding = kBindingBrdfLut) uniform sampler2D brdfLut;
layout(std430, set = 0, binding = kBindingLights) readonly buffer Lights { GpuLight lights[]; };
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DArrayShadow shadowMap;
layout(std430, set = 0, binding = kBindingShadowViews) readonly buffer ShadowViews { ShadowView shadowViews[]; };
#include "shared/shadows.glsl"
layout(set = 0, binding = kBindingBackdrop) uniform sampler2D backdrop;  // frame.backdrop.x mips
layout(set = 1, binding = kBindingMaterialUniforms) uniform Material { MaterialUniforms material; };
layout(set = 1, binding = kBindingMaterialTextures) uniform sampler2D textures[kTextureSlotCount];

layout(location = 0) out vec4 outColor;

// The material features this pipeline is specialised for (kMaterialFeature* bits, set by
// Pipelines::forward): the code of the others is compiled out.
layout(constant_id = 0) const int kMaterialFeatures = 0;
const bool kTransmissionPipeline = (kMaterialFeatures & kMaterialFeatureTransmission) != 0;
const bool kIridescencePipeline = (kMaterialFeatures & kMaterialFeatureIridescence) != 0;
const bool kParallaxPipeline = (kMaterialFeatures & kMaterialFeatureParallax) != 0;

#include "shared/material_surface.glsl"

// Radiance arriving from light i at p (colour × attenuation) and the direction toward it.
vec3 incidentLight(GpuLight light, vec3 p, out vec3 l) {
    int kind = int(light.positionType.w);
    if (kind == kLightDirectional) {
        l = -normalize(light.directionRange.xyz);
        return light.colorR0.rgb;
    }
    vec3 d = light.positionType.xyz - p;
    float r = length(d);
    l = d / max(r, 1e-4);
    float attenuation;
    if (int(light.cone.z) == kFalloffKhr) {
        float range = light.directionRange.w;
        float window = range > 0.0 ? clamp(1.0 - pow(r / range, 4.0), 0.0, 1.0) : 1.0;
        attenuation = window * window / max(r * r, 1e-8);
    } else {
        float ratio = light.colorR0.w / max(r, 1e-4);
        attenuation = ratio * ratio;
    }
    if (kind == kLightSpot) {
        float cd = dot(normalize(light.directionRange.xyz), -l);
        float cone;
        if (light.cone.x <= light.cone.y) {
            cone = step(light.cone.y, cd);  // inner = outer: a hard edge (both ramps divide by 0)
        } else if (int(light.cone.z) == kFalloffKhr) {
            float t = clamp((cd - light.cone.y) / (light.cone.x - light.cone.y), 0.0, 1.0);
            cone = t * t;  // KHR_lights_punctual: the squared linear ramp
        } else {
            cone = smoothstep(light.cone.y, light.cone.x, cd);  // scene spots (docs/shading.md)
        }
        attenuation *= cone;
    }
    return light.colorR0.rgb * attenuation;
}

// The bent normal for an anisotropic lobe's environment light: n turned toward the plane that
// holds the grain direction and v, the more the stronger and smoother the anisotropy.
vec3 anisotropicBentNormal(vec3 n, vec3 v, vec3 t, vec3 b, float anisotropy, float roughness) {
    vec3 grain = b;  // the lobe stretches along t, so reflections streak across it
    vec3 across = cross(grain, v);
    vec3 bent = cross(across, grain);
    float bend = 1.0 - anisotropy * (1.0 - roughness);
    bend *= bend;
    bend *= bend;
    return normalize(mix(bent, n, bend));
}

// The opaque scene behind a transmissive surface where a ray leaving it at world point p meets
// it on screen, as blurred as a lobe of `roughness` (transmission.h): the Sample Viewer's mip
// log2(size) · roughness, so that roughness 1 reads the 1×1 mip, the scene's mean.
vec3 backdropRadiance(vec3 p, float roughness) {
    vec4 clip = frame.viewProj * vec4(p, 1.0);
    vec2 uv = clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5;
    float lod = min(frame.backdrop.y * roughness, frame.backdrop.x - 1.0);
    return textureLod(backdrop, uv, lod).rgb;
}

// A row of the BRDF table (shaders/brdf_lut.comp): split-sum (A, B) and the sheen albedo.
vec4 brdfTable(float NoV, float roughness) { return texture(brdfLut, vec2(NoV, roughness)); }

void main() {
    // A single-sided back face of a draw the pipeline does not cull (mirroring skin joints).
    if (inFacing.y != 0.0 && !frontFacing() && material.alpha.z == 0.0) discard;
    Surface s = readSurface();
    // Baked ambient occlusion stands in for a missing occlusion texture, and so applies where the
    // thesis's occlusion does (IBL diffuse, ambient, specular visibility); it never multiplies a texture.
    if ((frame.features.x & kFeatureAmbientOcclusion) != 0 && !hasTexture(kTexOcclusion))
        s.occlusion = inBakedOcclusion;
    int alphaMode = int(material.alpha.y);
    if (alphaMode == kAlphaMask && s.alpha < material.alpha.x) discard;
    float alpha = alphaMode == kAlphaBlend ? s.alpha : 1.0;

    vec3 v = normalize(frame.cameraPos.xyz - inWorldPos);
    vec3 n = s.n;
    float NoV = max(dot(n, v), kMinDot);
    vec3 f0 = layeredF0(s.baseColor, s.metallic, s.dielectricF0, s.specularWeight);
    vec3 f90 = layeredF90(s.metallic, s.specularWeight);
    // KHR_materials_iridescence: the film's Fresnel F_film at n·v (iridescence.h, as the Sample
    // Viewer evaluates it once per pixel) replaces the base's Fresnel by the share `film`.
    float film = kIridescencePipeline && s.iridescence > 0.0 ? s.iridescence : 0.0;
    vec3 filmF = film > 0.0 ? iridescentFresnel(material.iridescence.y, NoV, s.iridescenceThickness, f0, f90) : vec3(0.0);
    vec3 compensationF0 = mix(f0, filmF, film);  // the specular lobe's F0 for its compensation
    int features = frame.features.x;
    float roughness = s.roughness;  // after specular anti-aliasing (the material's is s.roughness)
    float coatRoughness = s.clearcoatRoughness;
    if ((features & kFeatureSpecularAntiAliasing) != 0) {
        float alpha2 = roughness * roughness * roughness * roughness;
        alpha2 = toksvigAlpha2(geometricAaAlpha2(s.ng, alpha2), s.normalLength);
        roughness = sqrt(sqrt(alpha2));
        if (s.clearcoat > 0.0) {
            float coatAlpha2 = geometricAaAlpha2(s.ng, coatRoughness * coatRoughness * coatRoughness * coatRoughness);
            coatRoughness = sqrt(sqrt(coatAlpha2));
        }
    }
    float alphaR = roughness * roughness;
    bool multipleScattering = (features & kFeatureMultipleScattering) != 0;
    vec3 compensation = vec3(1.0);  // of the lights' and split-sum's specular (the BRDF table's Ess)
    if (multipleScattering && frame.features.y != 0) compensation = energyCompensation(brdfLut, compensationF0, NoV, roughness);
    vec3 iblCompensation = compensation;

    // The layers (shared/material_layers.h); their albedo tables are bound whenever a material
    // has a coat or a sheen (Renderer: needsBrdfTable).
    LayeredSurface layered;
    layered.baseColor = s.baseColor;
    layered.metallic = s.metallic;
    layered.roughness = roughness;
    layered.f0 = f0;
    layered.f90 = f90;
    layered.specularWeight = s.specularWeight;
    layered.specularCompensation = compensation;
    layered.n = n;
    layered.sheenColor = s.sheenColor;
    layered.sheenRoughness = s.sheenRoughness;
    bool sheen = maxComponent(s.sheenColor) > 0.0;
    layered.sheenAlbedoV = sheen ? brdfTable(NoV, s.sheenRoughness).b : 0.0;
    layered.clearcoat = s.clearcoat;
    layered.clearcoatRoughness = coatRoughness;
    layered.clearcoatNormal = s.clearcoatNormal;
    layered.anisotropy = s.anisotropy;
    layered.anisotropicT = s.anisotropicT;
    layered.anisotropicB = s.anisotropicB;
    layered.iridescence = film;
    layered.iridescenceFresnel = filmF;
    float coatNoV = max(dot(s.clearcoatNormal, v), kMinDot);
    // The coat's lobe gets the base's multiple-scattering compensation (F0 0.04), and what it
    // passes on is 1 − its compensated albedo, so coat + base still reflect at most 1.
    float coatCompensation = 1.0;
    layered.clearcoatAlbedoV = 0.0;
    if (s.clearcoat > 0.0) {
        vec2 ab = brdfTable(coatNoV, coatRoughness).rg;
        if (multipleScattering) coatCompensation = energyCompensation(vec3(kClearcoatF0), ab.x + ab.y).x;
        layered.clearcoatAlbedoV = kClearcoatF0 * ab.x + ab.y;
    }
    layered.clearcoatCompensation = coatCompensation;
    // What reaches the base (and, for the coat's share, the sheen) of light from the environment.
    float coatPasses = clearcoatPasses(layered);
    float basePasses = coatPasses * (sheen ? sheenScaling(s.sheenColor, layered.sheenAlbedoV) : 1.0);

    // KHR_materials_transmission (shared/transmission.h): the dielectric's diffuse becomes the
    // light that passes through the surface — the backdrop behind it, and lights behind it.
    float ior = material.layers.x;
    bool transmissive = kTransmissionPipeline && s.transmission > 0.0 && !s.unlit && frame.backdrop.x > 0.0;
    vec3 transmissionRay = transmissive ? volumeTransmissionRay(n, v, s.thickness, ior) : vec3(0.0);
    // What the interface's (1 − F) is multiplied by: the dielectric's base colour through the volume.
    vec3 transmissionTint = (1.0 - s.metallic) * s.baseColor *
                            volumeTransmittance(s.attenuationColor, s.inverseAttenuationDistance, length(transmissionRay));
    vec3 directTransmission = vec3(0.0);

    vec3 directDiffuse = vec3(0.0), directSpecular = vec3(0.0), directSheen = vec3(0.0), directCoat = vec3(0.0);
    vec3 firstF = vec3(0.0);
    float firstD = 0.0, firstG = 0.0, firstShadow = 1.0;
    for (int i = 0; i < frame.modes.z; ++i) {
        vec3 l;
        vec3 radiance = incidentLight(lights[i], inWorldPos, l);
        float NoL = dot(n, l);
        // Light from behind a transmissive surface passes through it (transmission.h); the
        // light is seen from the surface point, and transmissive draws cast no shadow on it.
        bool through = transmissive && NoL < 0.0;
        // A normal map can turn n toward a light the surface itself hides: with shadows that is
        // a shadow (the depth test would agree), without them the thesis's shading is kept.
        bool selfShadowed = !through && lights[i].cone.w >= 0.0 && dot(s.ng, l) <= 0.0;
        if (selfShadowed && i == 0) firstShadow = 0.0;
        if (!through && NoL <= 0.0 && (s.clearcoat <= 0.0 || dot(s.clearcoatNormal, l) <= 0.0)) continue;
        if (i == 0 && NoL > 0.0) {
            vec3 h = normalize(l + v);
            firstF = mix(F_SchlickSG(f0, f90, max(dot(v, h), 0.0)), filmF, film);
            firstD = D_GGX(max(dot(n, h), 0.0), alphaR);
            firstG = G_Smith(NoL, NoV, kPunctual(roughness));
        }
        if (selfShadowed) continue;
        if (max(radiance.r, max(radiance.g, radiance.b)) <= 0.0) continue;  // outside a cone or range
        vec3 receiverNormal = through && dot(s.ng, l) < 0.0 ? -s.ng : s.ng;  // offset toward the light
        float visibility = shadowVisibility(lights[i], inWorldPos, receiverNormal, l, frame.shadow.x, frame.shadow.y);
        visibility *= parallaxLightVisibility(l);  // the relief's own shadow (no-op without a height map)
        if (i == 0) firstShadow = visibility;
        if (visibility <= 0.0) continue;
        radiance *= visibility;
        if (through) {
            directTransmission += punctualTransmission(n, v, l, roughness, ior, f0, f90, transmissionTint) * radiance * basePasses;
            continue;
        }
        float sheenAlbedoL = sheen ? brdfTable(max(NoL, kMinDot), s.sheenRoughness).b : 0.0;
        LayerReflectance r = layeredReflectance(layered, l, v, sheenAlbedoL);
        directDiffuse += r.diffuse * radiance;
        directSpecular += r.specular * radiance;
        directSheen += r.sheen * radiance;
        directCoat += r.coat * radiance;
    }

    vec3 iblDiffuse = vec3(0.0), iblSpecular = vec3(0.0), iblSheen = vec3(0.0), iblCoat = vec3(0.0);
    float specularVisibility = s.occlusion;  // the thesis: occlusion scales specular like diffuse
    if ((features & kFeatureSpecularOcclusion) != 0) specularVisibility = specularOcclusion(NoV, s.occlusion, alphaR);
    if ((features & kFeatureHorizonOcclusion) != 0) specularVisibility *= horizonOcclusion(reflect(-v, n), s.ng);
    if (frame.modes.x != kIblOff) {
        bool splitSum = frame.modes.x == kIblSplitSum;
        // An anisotropic lobe is looked up around a normal bent toward the grain (as the Khronos
        // Sample Viewer and Filament do): an isotropic lobe about it stands in for the stretched one.
        vec3 lobeNormal = s.anisotropy > 0.0 ? anisotropicBentNormal(n, v, s.anisotropicT, s.anisotropicB, s.anisotropy, roughness) : n;
        if (splitSum)
            iblSpecular = splitSumSpecular(prefilteredMap, brdfLut, lobeNormal, v, f0, f90, filmF, film, roughness,
                                           frame.shading.w, frame.env);
        else {
            float lobeAlbedo;
            iblSpecular = importanceSampledSpecular(environmentMap, lobeNormal, v, f0, f90, filmF, film, roughness,
                                                    uint(frame.shading.y), frame.shading.z, frame.env.w, frame.env,
                                                    lobeAlbedo);
            if (multipleScattering) iblCompensation = energyCompensation(compensationF0, lobeAlbedo);
        }
        iblSpecular *= iblCompensation * basePasses;
        // SH coefficients are in the environment's frame: rotate n the way the specular lookups do.
        vec3 irradiance = shIrradiance(frame.sh, environmentDirection(n, frame.env)) * frame.env.x;
        if (frame.modes.w != 0) {
            vec3 kD = mix(vec3(1.0) - F_SchlickSG(f0, f90, NoV), vec3(1.0 - maxComponent(filmF)), film) * (1.0 - s.metallic);
            iblDiffuse = kD * s.baseColor * irradiance * basePasses;
        }
        // The sheen lobe is broad: lit by the irradiance (exact in a uniform environment).
        if (sheen) iblSheen = s.sheenColor * layered.sheenAlbedoV * irradiance * coatPasses * s.occlusion;
        if (s.clearcoat > 0.0) {
            vec3 coatF0 = vec3(kClearcoatF0), coatF90 = vec3(1.0);
            float coatLobeAlbedo;
            float coatIblCompensation = coatCompensation;
            if (splitSum) {
                iblCoat = splitSumSpecular(prefilteredMap, brdfLut, s.clearcoatNormal, v, coatF0, coatF90, vec3(0.0), 0.0,
                                           coatRoughness, frame.shading.w, frame.env);
            } else {
                iblCoat = importanceSampledSpecular(environmentMap, s.clearcoatNormal, v, coatF0, coatF90, vec3(0.0), 0.0,
                                                    coatRoughness, uint(frame.shading.y), frame.shading.z, frame.env.w,
                                                    frame.env, coatLobeAlbedo);
                // As the base's lobe: the same samples' Ess, so a furnace sees no amplified noise.
                if (multipleScattering) coatIblCompensation = energyCompensation(coatF0, coatLobeAlbedo).x;
            }
            iblCoat *= s.clearcoat * coatIblCompensation * specularVisibility;
        }
        iblDiffuse *= s.occlusion;
        iblSpecular *= specularVisibility;
    }
    vec3 ambient = frame.shading.x * s.baseColor * s.occlusion * basePasses;
    vec3 transmitted = vec3(0.0);
    if (transmissive) {
        // The lobe's directional albedo E = F0·A + f90·B is reflected; 1 − E passes on.
        vec2 ab = brdfTable(NoV, roughness).rg;
        vec3 albedo = f0 * ab.x + f90 * ab.y;
        vec3 throughBackdrop = (vec3(1.0) - albedo) * transmissionTint *
                               backdropRadiance(inWorldPos + transmissionRay, transmissionRoughness(roughness, ior)) * basePasses;
        transmitted = s.transmission * (directTransmission + throughBackdrop);
        directDiffuse *= 1.0 - s.transmission;
        iblDiffuse *= 1.0 - s.transmission;
        ambient *= 1.0 - s.transmission;
    }
    vec3 emissive = s.emissive;
    // Points and lines without normals (layers.y 2): base colour + emissive, as glTF recommends.
    vec3 unlitColor = material.layers.y > 1.5 ? s.baseColor + s.emissive : s.baseColor;
    if (s.unlit) {  // KHR_materials_unlit: the base colour is the result; nothing else applies
        directDiffuse = directSpecular = directSheen = directCoat = vec3(0.0);
        iblDiffuse = iblSpecular = iblSheen = iblCoat = ambient = emissive = transmitted = vec3(0.0);
    }
    vec3 allSpecular = directSpecular + directSheen + directCoat + iblSpecular + iblSheen + iblCoat;
    vec3 direct = directDiffuse + directSpecular + directSheen + directCoat;
    vec3 ibl = iblDiffuse + iblSpecular + iblSheen + iblCoat;

    vec3 color;
    switch (frame.modes.y) {
        case kViewBaseColor: color = s.baseColor; break;
        case kViewNormal: color = n * 0.5 + 0.5; break;
        case kViewTangent: color = s.tangent * 0.5 + 0.5; break;
        case kViewUv0: color = vec3(fract(inUv0), 0.0); break;
        case kViewMetallic: color = vec3(s.metallic); break;
        case kViewRoughness: color = vec3(s.roughness); break;
        case kViewAaRoughness: color = vec3(roughness); break;
        case kViewShadow: color = vec3(firstShadow); break;
        case kViewSpecularOcclusion: color = vec3(specularVisibility); break;
        case kViewEnergyCompensation: color = iblCompensation - 1.0; break;
        case kViewOcclusion: color = vec3(s.occlusion); break;
        case kViewAmbientOcclusion: color = vec3(inBakedOcclusion); break;
        case kViewEmissive: color = emissive; break;
        case kViewFresnel: color = firstF; break;
        case kViewDistribution: color = vec3(firstD); break;
        case kViewGeometry: color = vec3(firstG); break;
        case kViewDiffuse: color = directDiffuse + iblDiffuse; break;
        case kViewSpecular: color = allSpecular; break;
        case kViewDirect: color = direct; break;
        case kViewIbl: color = ibl; break;
        case kViewAmbient: color = ambient; break;
        case kViewClearcoat: color = directCoat + iblCoat; break;
        case kViewSheen: color = directSheen + iblSheen; break;
        case kViewTransmission: color = transmitted; break;
        case kViewIridescence: color = filmF; break;
        case kViewParallax:
            color = parallaxHit.found ? vec3(parallaxOffset * (0.5 / material.parallax.x) + 0.5, parallaxHit.depth)
                                       : vec3(0.5, 0.5, 0.0);
            break;
        case kViewAnisotropy: color = s.anisotropy > 0.0 ? s.anisotropicT * 0.5 + 0.5 : vec3(0.0); break;
        case kViewDepth: {
            float dist = length(frame.cameraPos.xyz - inWorldPos);
            color = vec3(clamp((dist - frame.depthRange.x) / (frame.depthRange.y - frame.depthRange.x), 0.0, 1.0));
            break;
        }
        default: color = s.unlit ? unlitColor : direct + ibl + ambient + emissive + transmitted; break;
    }
    // Premultiplied alpha, so blending is "over" and the EXR stores associated alpha.
    outColor = vec4(color * alpha, alpha);
}
