#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"
#include "shared/brdf.h"
#include "shared/ibl.glsl"
#include "shared/shading_terms.glsl"

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(set = 0, binding = kBindingFrameUniforms) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = kBindingEnvironment) uniform samplerCube environmentMap;
layout(set = 0, binding = kBindingPrefiltered) uniform samplerCube prefilteredMap;
layout(set = 0, binding = kBindingBrdfLut) uniform sampler2D brdfLut;
layout(std430, set = 0, binding = kBindingLights) readonly buffer Lights { GpuLight lights[]; };
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DArrayShadow shadowMap;
layout(std430, set = 0, binding = kBindingShadowViews) readonly buffer ShadowViews { ShadowView shadowViews[]; };
#include "shared/shadows.glsl"
layout(set = 1, binding = kBindingMaterialUniforms) uniform Material { MaterialUniforms material; };
layout(set = 1, binding = kBindingMaterialTextures) uniform sampler2D textures[kTextureSlotCount];

layout(location = 0) out vec4 outColor;

bool hasTexture(int slot) { return (material.texCoordB.y & (1 << slot)) != 0; }

vec2 slotUv(int slot, int set) {
    vec2 uv = set == 1 ? inUv1 : inUv0;
    vec4 r0 = material.uvTransform[slot * 2], r1 = material.uvTransform[slot * 2 + 1];
    return vec2(dot(r0.xyz, vec3(uv, 1.0)), dot(r1.xyz, vec3(uv, 1.0)));
}

vec4 sampleSlot(int slot, int set) { return texture(textures[slot], slotUv(slot, set)); }

struct Surface {
    vec3 baseColor;
    float alpha;
    float metallic;
    float roughness;
    float occlusion;
    vec3 emissive;
    vec3 n;        // shading normal (world)
    vec3 ng;       // geometric (interpolated, face-oriented) normal
    vec3 tangent;  // world tangent (for the debug view)
    float normalLength;  // length of the mip-filtered normal-map texel (1 without a normal map)
};

Surface readSurface() {
    Surface s;
    vec4 base = material.baseColorFactor * inColor;
    if (hasTexture(kTexBaseColor)) base *= sampleSlot(kTexBaseColor, material.texCoordA.x);
    s.baseColor = base.rgb;
    s.alpha = base.a;
    s.metallic = material.params.x;
    s.roughness = material.params.y;
    if (hasTexture(kTexMetallicRoughness)) {
        vec4 mr = sampleSlot(kTexMetallicRoughness, material.texCoordA.y);
        s.roughness *= mr.g;
        s.metallic *= mr.b;
    }
    s.metallic = clamp(s.metallic, 0.0, 1.0);
    s.roughness = clamp(s.roughness, 0.0, 1.0);
    s.occlusion = 1.0;
    if (hasTexture(kTexOcclusion))
        s.occlusion = 1.0 + material.params.w * (sampleSlot(kTexOcclusion, material.texCoordA.w).r - 1.0);
    s.emissive = material.emissive.rgb;
    if (hasTexture(kTexEmissive)) s.emissive *= sampleSlot(kTexEmissive, material.texCoordB.x).rgb;

    vec3 n = normalize(inNormal);
    vec3 t = inTangent.xyz;
    s.tangent = length(t) > 0.0 ? normalize(t - n * dot(n, t)) : vec3(0.0);
    vec3 b = cross(n, s.tangent) * (inTangent.w < 0.0 ? -1.0 : 1.0);
    // A back face of a double-sided material is the same sheet seen from behind: its surface
    // normals are the negated front ones, so the whole tangent frame flips (not only n).
    if (!gl_FrontFacing) {
        n = -n;
        s.tangent = -s.tangent;
        b = -b;
    }
    s.ng = n;
    s.normalLength = 1.0;
    if (hasTexture(kTexNormal) && material.texCoordB.z != 0 && length(t) > 0.0) {
        vec3 tn = sampleSlot(kTexNormal, material.texCoordA.z).xyz * 2.0 - 1.0;
        s.normalLength = length(tn);
        tn.xy *= material.params.z;
        n = normalize(mat3(s.tangent, b, n) * tn);
    }
    s.n = n;
    return s;
}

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

void main() {
    Surface s = readSurface();
    int alphaMode = int(material.alpha.y);
    if (alphaMode == kAlphaMask && s.alpha < material.alpha.x) discard;
    float alpha = alphaMode == kAlphaBlend ? s.alpha : 1.0;

    vec3 v = normalize(frame.cameraPos.xyz - inWorldPos);
    vec3 n = s.n;
    float NoV = max(dot(n, v), kMinDot);
    vec3 f0 = baseF0(s.baseColor, s.metallic);
    int features = frame.features.x;
    float roughness = s.roughness;  // after specular anti-aliasing (the material's is s.roughness)
    if ((features & kFeatureSpecularAntiAliasing) != 0) {
        float alpha2 = roughness * roughness * roughness * roughness;
        alpha2 = toksvigAlpha2(geometricAaAlpha2(s.ng, alpha2), s.normalLength);
        roughness = sqrt(sqrt(alpha2));
    }
    float alphaR = roughness * roughness;
    bool multipleScattering = (features & kFeatureMultipleScattering) != 0;
    vec3 compensation = vec3(1.0);  // of the lights' and split-sum's specular (the BRDF table's Ess)
    if (multipleScattering && frame.features.y != 0) compensation = energyCompensation(brdfLut, f0, NoV, roughness);
    vec3 iblCompensation = compensation;

    vec3 directDiffuse = vec3(0.0), directSpecular = vec3(0.0);
    vec3 firstF = vec3(0.0);
    float firstD = 0.0, firstG = 0.0, firstShadow = 1.0;
    for (int i = 0; i < frame.modes.z; ++i) {
        vec3 l;
        vec3 radiance = incidentLight(lights[i], inWorldPos, l);
        float NoL = dot(n, l);
        // A normal map can turn n toward a light the surface itself hides: with shadows that is
        // a shadow (the depth test would agree), without them the thesis's shading is kept.
        bool selfShadowed = lights[i].cone.w >= 0.0 && dot(s.ng, l) <= 0.0;
        if (selfShadowed && i == 0) firstShadow = 0.0;
        if (NoL <= 0.0) continue;
        vec3 h = normalize(l + v);
        float NoH = max(dot(n, h), 0.0), VoH = max(dot(v, h), 0.0);
        vec3 F = F_SchlickSG(f0, VoH);
        float D = D_GGX(NoH, alphaR);
        float G = G_Smith(NoL, NoV, kPunctual(roughness));
        if (i == 0) { firstF = F; firstD = D; firstG = G; }
        if (selfShadowed) continue;
        if (max(radiance.r, max(radiance.g, radiance.b)) <= 0.0) continue;  // outside a cone or range
        float visibility = shadowVisibility(lights[i], inWorldPos, s.ng, l, frame.shadow.x, frame.shadow.y);
        if (i == 0) firstShadow = visibility;
        if (visibility <= 0.0) continue;
        radiance *= visibility;
        directDiffuse += diffuseBrdfCoupled(s.baseColor, f0, s.metallic, NoL, NoV) * radiance * NoL;
        directSpecular += specularBrdf(F, D, G, NoL, NoV) * radiance * NoL;
    }
    directSpecular *= compensation;

    vec3 iblDiffuse = vec3(0.0), iblSpecular = vec3(0.0);
    float specularVisibility = s.occlusion;  // the thesis: occlusion scales specular like diffuse
    if ((features & kFeatureSpecularOcclusion) != 0) specularVisibility = specularOcclusion(NoV, s.occlusion, alphaR);
    if ((features & kFeatureHorizonOcclusion) != 0) specularVisibility *= horizonOcclusion(reflect(-v, n), s.ng);
    if (frame.modes.x != kIblOff) {
        if (frame.modes.x == kIblSplitSum)
            iblSpecular = splitSumSpecular(prefilteredMap, brdfLut, n, v, f0, roughness, frame.shading.w, frame.env);
        else {
            float lobeAlbedo;
            iblSpecular = importanceSampledSpecular(environmentMap, n, v, f0, roughness, uint(frame.shading.y),
                                                    frame.shading.z, frame.env.w, frame.env, lobeAlbedo);
            if (multipleScattering) iblCompensation = energyCompensation(f0, lobeAlbedo);
        }
        iblSpecular *= iblCompensation;
        if (frame.modes.w != 0) {
            vec3 kD = (vec3(1.0) - F_SchlickSG(f0, NoV)) * (1.0 - s.metallic);
            // SH coefficients are in the environment's frame: rotate n the way the specular lookups do.
            iblDiffuse = kD * s.baseColor * shIrradiance(frame.sh, environmentDirection(n, frame.env)) * frame.env.x;
        }
        iblDiffuse *= s.occlusion;
        iblSpecular *= specularVisibility;
    }
    vec3 ambient = frame.shading.x * s.baseColor * s.occlusion;
    vec3 direct = directDiffuse + directSpecular;
    vec3 ibl = iblDiffuse + iblSpecular;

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
        case kViewEmissive: color = s.emissive; break;
        case kViewFresnel: color = firstF; break;
        case kViewDistribution: color = vec3(firstD); break;
        case kViewGeometry: color = vec3(firstG); break;
        case kViewDiffuse: color = directDiffuse + iblDiffuse; break;
        case kViewSpecular: color = directSpecular + iblSpecular; break;
        case kViewDirect: color = direct; break;
        case kViewIbl: color = ibl; break;
        case kViewAmbient: color = ambient; break;
        case kViewDepth: {
            float dist = length(frame.cameraPos.xyz - inWorldPos);
            color = vec3(clamp((dist - frame.depthRange.x) / (frame.depthRange.y - frame.depthRange.x), 0.0, 1.0));
            break;
        }
        default: color = direct + ibl + ambient + s.emissive; break;
    }
    // Premultiplied alpha, so blending is "over" and the EXR stores associated alpha.
    outColor = vec4(color * alpha, alpha);
}
