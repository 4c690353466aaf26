// Reads a material at a fragment: factors × textures, the shading frames (normal map, and the
// clearcoat's own normal map) and the KHR_materials_* layer parameters. GLSL only. The including
// shader declares `material` (MaterialUniforms), `textures[]`, the vertex inputs (with `inFacing`
// and `inThicknessScale`)
// and `brdfLut`.
#ifndef PBR_MATERIAL_SURFACE_GLSL
#define PBR_MATERIAL_SURFACE_GLSL

#include "shared/gpu_types.h"
#include "shared/material_layers.h"

bool hasTexture(int slot) { return (material.texCoordB.y & (1 << slot)) != 0; }

// Parallax occlusion mapping (shared/parallax.h): the UV offset of the fragment's hit in the
// relief, added to every texture's UV of the height map's UV set before its transform.
vec2 parallaxOffset = vec2(0.0);
int parallaxSet = -1;  // the height map's UV set while an offset applies, else -1

vec2 transformedUv(int slot, vec2 uv) {
    vec4 r0 = material.uvTransform[slot * 2], r1 = material.uvTransform[slot * 2 + 1];
    return vec2(dot(r0.xyz, vec3(uv, 1.0)), dot(r1.xyz, vec3(uv, 1.0)));
}

vec2 slotUv(int slot, int set) {
    vec2 uv = set == 1 ? inUv1 : inUv0;
    if (set == parallaxSet) uv += parallaxOffset;
    return transformedUv(slot, uv);
}

vec4 sampleSlot(int slot, int set) { return texture(textures[slot], slotUv(slot, set)); }

// The height map, sampled with its texture-space derivatives taken once before the ray march
// (inside its loops neighbouring fragments take different paths, so implicit ones are undefined).
vec2 heightUvDx = vec2(0.0), heightUvDy = vec2(0.0);
float parallaxHeight(vec2 uv) {
    return textureGrad(textures[kTexHeight], transformedUv(kTexHeight, uv), heightUvDx, heightUvDy).r;
}
#include "shared/parallax.h"

// Where the view ray met the relief, for the lights' self-shadowing (pbr.frag).
struct ParallaxHit {
    bool found;  // a march ran (material with a height map, render.parallax on)
    vec2 uv;         // raw UV of the hit (UV set material.parallax.y)
    float depth;     // [0, 1] of the relief depth
    mat3 toTangent;  // world → tangent space
};
ParallaxHit parallaxHit = ParallaxHit(false, vec2(0.0), 0.0, mat3(1.0));

// Offsets every texture lookup of the fragment's UV set by the parallax march (a material with a
// height map and a tangent frame, render.parallax on).
void applyParallax(mat3 tangentFrame) {
    if (!kParallaxPipeline || !hasTexture(kTexHeight) || material.parallax.x <= 0.0 ||
        (frame.features.x & kFeatureParallax) == 0)
        return;
    int set = int(material.parallax.y);
    vec2 uv = set == 1 ? inUv1 : inUv0;
    vec2 heightUv = transformedUv(kTexHeight, uv);
    heightUvDx = dFdx(heightUv);
    heightUvDy = dFdy(heightUv);
    mat3 toTangent = transpose(tangentFrame);  // orthonormal: t ⟂ n, b = ±n × t
    vec3 viewTs = toTangent * normalize(frame.cameraPos.xyz - inWorldPos);
    vec3 hit = parallaxMarch(uv, viewTs, material.parallax.x);
    parallaxOffset = hit.xy;
    parallaxSet = set;
    parallaxHit = ParallaxHit(true, uv + hit.xy, hit.z, toTangent);
}

// The relief's shadow toward world direction l (1 without parallax).
float parallaxLightVisibility(vec3 l) {
    if (!parallaxHit.found) return 1.0;
    return parallaxShadow(parallaxHit.uv, parallaxHit.depth, parallaxHit.toTangent * l, material.parallax.x);
}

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
    bool unlit;
    vec3 dielectricF0;     // KHR_materials_ior × KHR_materials_specular colour
    float specularWeight;  // KHR_materials_specular
    float clearcoat;
    float clearcoatRoughness;
    vec3 clearcoatNormal;  // the geometric normal unless a clearcoat normal map bends it
    vec3 sheenColor;
    float sheenRoughness;
    float anisotropy;      // 0 without the extension or without a tangent frame
    vec3 anisotropicT;     // unit, ⟂ n (zero when anisotropy is 0)
    vec3 anisotropicB;
    float transmission;    // KHR_materials_transmission factor × texture (0: opaque)
    float thickness;       // KHR_materials_volume, world units (0: thin-walled)
    vec3 attenuationColor;
    float inverseAttenuationDistance;  // 0: no absorption
    float iridescence;     // KHR_materials_iridescence factor × texture .r
    float iridescenceThickness;  // nm
};

// A tangent-space normal-map texel of `slot` in the frame (t, b, n), its xy scaled by `scale`.
vec3 mappedNormal(int slot, int set, float scale, mat3 frame, out float texelLength) {
    vec3 tn = sampleSlot(slot, set).xyz * 2.0 - 1.0;
    texelLength = length(tn);
    tn.xy *= scale;
    return normalize(frame * tn);
}

void readLayers(inout Surface s) {
    s.unlit = material.layers.y != 0.0;
    s.specularWeight = material.specular.w;
    if (hasTexture(kTexSpecular)) s.specularWeight *= sampleSlot(kTexSpecular, material.texCoordD.y).a;
    vec3 specularColor = material.specular.rgb;
    if (hasTexture(kTexSpecularColor)) specularColor *= sampleSlot(kTexSpecularColor, material.texCoordD.z).rgb;
    s.dielectricF0 = dielectricF0(material.layers.x, specularColor);
    s.clearcoat = material.layers.z;
    if (hasTexture(kTexClearcoat)) s.clearcoat *= sampleSlot(kTexClearcoat, material.texCoordC.x).r;
    s.clearcoatRoughness = material.layers.w;
    if (hasTexture(kTexClearcoatRoughness)) s.clearcoatRoughness *= sampleSlot(kTexClearcoatRoughness, material.texCoordC.y).g;
    s.clearcoatRoughness = clamp(s.clearcoatRoughness, 0.0, 1.0);
    s.sheenColor = material.sheen.rgb;
    if (hasTexture(kTexSheenColor)) s.sheenColor *= sampleSlot(kTexSheenColor, material.texCoordC.w).rgb;
    s.sheenRoughness = material.sheen.w;
    if (hasTexture(kTexSheenRoughness)) s.sheenRoughness *= sampleSlot(kTexSheenRoughness, material.texCoordD.x).a;
    s.sheenRoughness = clamp(s.sheenRoughness, 0.0, 1.0);
    s.iridescence = material.iridescence.x;
    if (material.iridescence.x > 0.0 && hasTexture(kTexIridescence))
        s.iridescence *= sampleSlot(kTexIridescence, material.texCoordE.z).r;
    float thicknessMix = 1.0;  // the maximum without a texture
    if (material.iridescence.x > 0.0 && hasTexture(kTexIridescenceThickness))
        thicknessMix = sampleSlot(kTexIridescenceThickness, material.texCoordE.w).g;
    s.iridescenceThickness = mix(material.iridescence.z, material.iridescence.w, thicknessMix);
}

// KHR_materials_transmission and KHR_materials_volume. The thickness is given in the model's
// units: the vertex shader passes the model's scale (inThicknessScale).
void readTransmission(inout Surface s) {
    s.transmission = material.transmission.x;
    if (hasTexture(kTexTransmission)) s.transmission *= sampleSlot(kTexTransmission, material.texCoordE.x).r;
    s.transmission = clamp(s.transmission, 0.0, 1.0);
    s.thickness = material.transmission.y * inThicknessScale;
    if (hasTexture(kTexThickness)) s.thickness *= sampleSlot(kTexThickness, material.texCoordE.y).g;
    s.attenuationColor = material.attenuation.rgb;
    s.inverseAttenuationDistance = material.transmission.z;
}

// KHR_materials_anisotropy: the direction (texture .rg in tangent space, else the tangent),
// rotated by the material's rotation, carried to world space and made ⟂ to the shading normal.
void readAnisotropy(inout Surface s, bool hasFrame, mat3 tangentFrame) {
    s.anisotropy = 0.0;
    s.anisotropicT = vec3(0.0);
    s.anisotropicB = vec3(0.0);
    float strength = material.anisotropy.x;
    if (strength <= 0.0 || !hasFrame) return;
    vec2 direction = vec2(1.0, 0.0);
    if (hasTexture(kTexAnisotropy)) {
        vec3 texel = sampleSlot(kTexAnisotropy, material.texCoordD.w).rgb;
        direction = texel.rg * 2.0 - 1.0;
        strength *= texel.b;
    }
    float c = material.anisotropy.y, sn = material.anisotropy.z;
    direction = vec2(c * direction.x - sn * direction.y, sn * direction.x + c * direction.y);
    vec3 t = tangentFrame * vec3(direction, 0.0);
    t -= s.n * dot(s.n, t);
    if (dot(t, t) < 1e-12 || strength <= 0.0) return;
    s.anisotropy = clamp(strength, 0.0, 1.0);
    s.anisotropicT = normalize(t);
    s.anisotropicB = cross(s.n, s.anisotropicT);
}

// Whether the fragment shows the primitive's front: gl_FrontFacing, flipped where a skin's joint
// matrices mirror the triangle (its screen-space winding is then reversed).
bool frontFacing() { return gl_FrontFacing == (inFacing.x > 0.0); }

Surface readSurface() {
    Surface s;
    // The shading frame first: the parallax march runs in it and moves every texture lookup.
    vec3 n = normalize(inNormal);
    vec3 t = inTangent.xyz;
    s.tangent = length(t) > 0.0 ? normalize(t - n * dot(n, t)) : vec3(0.0);
    vec3 b = cross(n, s.tangent) * (inTangent.w < 0.0 ? -1.0 : 1.0);
    // A back face of a double-sided material is the same sheet seen from behind: its surface
    // normals are the negated front ones, so the whole tangent frame flips (not only n).
    if (!frontFacing()) {
        n = -n;
        s.tangent = -s.tangent;
        b = -b;
    }
    bool hasFrame = material.texCoordB.z != 0 && length(t) > 0.0;
    if (hasFrame) applyParallax(mat3(s.tangent, b, n));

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

    s.ng = n;
    s.normalLength = 1.0;
    s.n = n;
    s.clearcoatNormal = n;
    if (hasTexture(kTexNormal) && hasFrame)
        s.n = mappedNormal(kTexNormal, material.texCoordA.z, material.params.z, mat3(s.tangent, b, n), s.normalLength);
    readLayers(s);
    readTransmission(s);
    readAnisotropy(s, hasFrame, mat3(s.tangent, b, n));
    if (s.clearcoat > 0.0 && hasTexture(kTexClearcoatNormal) && hasFrame) {
        float unused;
        s.clearcoatNormal = mappedNormal(kTexClearcoatNormal, material.texCoordC.z, material.alpha.w,
                                         mat3(s.tangent, b, n), unused);
    }
    return s;
}

#endif
