// A scene as the renderer consumes it: value types with every default filled in. Produced by the
// scene parser (scene_json.h) from a JSON file, or by defaultScene().
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json_fwd.hpp>

#include "assets/model.h"
#include "image/tonemap.h"
#include "shared/render_modes.h"

namespace pbr {

struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix;  // when set, replaces translation/rotation/scale
    glm::mat4 toMatrix() const;
};

// Overrides applied to one glTF material, addressed by name or by index. Unset = keep the file's.
struct MaterialOverride {
    std::optional<std::string> name;
    std::optional<int> index;
    std::string where;  // "FILE:/models/0/materials/Helmet": where errors about it point
    std::optional<glm::vec4> baseColorFactor;
    std::optional<float> metallicFactor, roughnessFactor;
    std::optional<glm::vec3> emissiveFactor;
    std::optional<float> emissiveStrength, normalScale, occlusionStrength, alphaCutoff;
    std::optional<AlphaMode> alphaMode;
    std::optional<bool> doubleSided;
    // KHR_materials_* layers (docs/scene-format.md, Material overrides).
    std::optional<bool> unlit;
    std::optional<float> ior, specularFactor, clearcoatFactor, clearcoatRoughnessFactor, sheenRoughnessFactor,
        anisotropyStrength, transmissionFactor, thicknessFactor, attenuationDistance, iridescenceFactor,
        iridescenceIor, heightScale;
    std::optional<glm::vec2> iridescenceThickness;  // [minimum, maximum] nm
    std::optional<glm::vec3> specularColorFactor, sheenColorFactor, attenuationColor;
    // Texture replacements: resolved absolute paths of image files.
    std::optional<std::filesystem::path> baseColorTexture, metallicRoughnessTexture, normalTexture,
        occlusionTexture, emissiveTexture, heightTexture;

    // The texture replacements with their scene keys, in glTF slot order (the one list that
    // parsing, --dump-scene, input checks and device-model keys walk).
    template <class Self>
    static auto textureOverrides(Self& m) {
        using Slot = std::conditional_t<std::is_const_v<Self>, const std::optional<std::filesystem::path>,
                                        std::optional<std::filesystem::path>>;
        return std::array<std::pair<const char*, Slot*>, 6>{
            {{"baseColorTexture", &m.baseColorTexture},
             {"metallicRoughnessTexture", &m.metallicRoughnessTexture},
             {"normalTexture", &m.normalTexture},
             {"occlusionTexture", &m.occlusionTexture},
             {"emissiveTexture", &m.emissiveTexture},
             {"heightTexture", &m.heightTexture}}};
    }
};

struct ModelDesc {
    std::filesystem::path path;  // resolved glTF path; empty when `builtin` is set
    std::string builtin;         // e.g. "sphere-grid" (see builtin_models.h)
    Transform transform;
    bool visible = true;
    std::vector<MaterialOverride> materials;
    // Which of the glTF file's scenes: by index or by name (at most one); default its `scene`.
    std::optional<size_t> gltfSceneIndex;
    std::string gltfSceneName;
    std::string variant;  // KHR_materials_variants name; empty = the file's default materials
    bool parallax = true;  // false: the model's height maps (heightTexture overrides) are ignored
};

// A light from the scene file. Point and spot use the thesis's attenuation (r0 / max(r, 1e-4))²;
// intensity multiplies colour (radiance-like units: a white light of intensity 1 at distance r0
// gives irradiance 1 on a surface facing it).
struct LightDesc {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f, 3.0f, 3.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // direction the light travels (directional, spot)
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float r0 = 1.0f;
    float innerConeDeg = 0.0f, outerConeDeg = 45.0f;
    bool enabled = true;
    bool castsShadow = true;  // with render.shadows: a shadow map (docs/shading.md, Shadows)
};

enum class EnvironmentKind {
    Studio,     // built-in procedural studio (soft key light, grey floor and walls) — default
    Sky,        // built-in procedural sky gradient with a sun
    Uniform,    // one colour in every direction (white furnace)
    Panorama,   // equirectangular image file (.hdr, .exr, .png, .jpg)
    CubeFaces,  // six images +X −X +Y −Y +Z −Z
};

struct EnvironmentDesc {
    EnvironmentKind kind = EnvironmentKind::Studio;
    std::filesystem::path file;                 // Panorama
    std::vector<std::filesystem::path> faces;   // CubeFaces: px, nx, py, ny, pz, nz
    glm::vec3 color{1.0f};                      // Uniform
    float rotationDeg = 0.0f;                   // about +Y
    float intensity = 1.0f;                     // linear multiplier
};

enum class BackgroundKind { Environment, Color, Transparent };

enum class CameraMode { Auto, LookAt, Gltf };

struct CameraDesc {
    CameraMode mode = CameraMode::Auto;  // Auto: frame all visible models (see docs)
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDeg = 45.0f;  // vertical
    float orbitDeg = 0.0f;  // turns the eye about the target around `up` (+: from +Z toward +X)
    float nearPlane = 0.0f, farPlane = 0.0f;  // 0 = derived from the scene bounds
    // Auto mode: how close the framing is. `fill` scales the bounding sphere's size in the frame
    // (1 = it touches the frame's shorter side; unset = a 5% margin, about 0.952); `distance`
    // fixes the distance from the target, so fov zooms like a lens. At most one of them.
    std::optional<float> fill, distance;
    // Gltf mode: camera of models[model] by name or index.
    int model = 0;
    std::optional<std::string> gltfName;
    std::optional<int> gltfIndex;
};

// Values are the shaders' codes (shaders/shared/render_modes.h), passed through unchanged.
enum class IblMode {
    Importance = shader::kIblImportance,  // thesis Algorithm 3: GGX importance sampling at render time
    SplitSum = shader::kIblSplitSum,      // prefiltered environment + BRDF LUT
    Off = shader::kIblOff,                // no image-based light
};

enum class DebugView {
    Final = shader::kViewFinal,
    BaseColor = shader::kViewBaseColor,
    Normal = shader::kViewNormal,
    Tangent = shader::kViewTangent,
    Uv0 = shader::kViewUv0,
    Metallic = shader::kViewMetallic,
    Roughness = shader::kViewRoughness,
    Occlusion = shader::kViewOcclusion,
    Emissive = shader::kViewEmissive,
    Fresnel = shader::kViewFresnel,
    Distribution = shader::kViewDistribution,
    Geometry = shader::kViewGeometry,
    Diffuse = shader::kViewDiffuse,
    Specular = shader::kViewSpecular,
    Direct = shader::kViewDirect,
    Ibl = shader::kViewIbl,
    Ambient = shader::kViewAmbient,
    Depth = shader::kViewDepth,
    SpecularOcclusion = shader::kViewSpecularOcclusion,
    EnergyCompensation = shader::kViewEnergyCompensation,
    AaRoughness = shader::kViewAaRoughness,
    Shadow = shader::kViewShadow,
    Clearcoat = shader::kViewClearcoat,
    Sheen = shader::kViewSheen,
    Anisotropy = shader::kViewAnisotropy,
    Transmission = shader::kViewTransmission,
    AmbientOcclusion = shader::kViewAmbientOcclusion,
    Iridescence = shader::kViewIridescence,
    Parallax = shader::kViewParallax,
};

// render.quality: a bundle of defaults (docs/shading.md, Quality presets); keys given beside it win.
enum class Quality { Draft, Default, Final, Thesis };

// Reconstruction filter for render.supersample (the pixel filter of offline renderers).
enum class PixelFilter { BlackmanHarris, Mitchell, Box };

struct RenderSettings {
    int width = 512, height = 512;
    int msaa = 4;
    IblMode ibl = IblMode::Importance;
    int iblSamples = 16;        // importance mode: GGX samples per pixel
    int prefilterSamples = 64;  // split-sum: GGX samples per prefiltered texel (filtered IS)
    bool iblDiffuse = true;  // false + ambient reproduces the thesis exactly
    float exposureEV = 0.0f;
    ToneMapper toneMapper = ToneMapper::Neutral;
    DebugView view = DebugView::Final;
    BackgroundKind background = BackgroundKind::Environment;
    glm::vec4 backgroundColor{0.0f, 0.0f, 0.0f, 1.0f};  // linear, for BackgroundKind::Color
    // Constant ambient × albedo × occlusion; unset = automatic (effectiveAmbient).
    std::optional<float> ambient;
    bool useGltfLights = true;
    Quality quality = Quality::Default;
    int supersample = 1;  // per axis: render supersample² samples per pixel, then filter down
    PixelFilter filter = PixelFilter::BlackmanHarris;
    // Terms beyond the thesis's pipeline (each switchable; Quality::Thesis turns them all off).
    bool multipleScattering = true;     // GGX energy compensation (Fdez-Agüera 2019, as Filament)
    bool specularAntiAliasing = false;  // roughness widened by normal variance (Tokuyoshi & Kaplanyan 2019, Toksvig 2004)
    bool specularOcclusion = false;     // occlusion texture → specular (Lagarde & de Rousiers 2014)
    bool horizonOcclusion = true;       // normal-mapped reflections below the geometric horizon
    // Per-vertex ambient occlusion traced on the CPU at load time for primitives whose material
    // has no occlusion texture (docs/shading.md, "Baked ambient occlusion").
    bool ambientOcclusion = false;
    int ambientOcclusionSamples = 128;        // cosine-weighted rays per vertex
    float ambientOcclusionDistance = 0.5f;    // ray length, × the visible models' bounding-box diagonal
    bool parallax = true;               // parallax occlusion mapping of height-mapped materials
    // Shadow maps for punctual lights (docs/shading.md, Shadows): one square depth layer per
    // directional or narrow spot light, six per point light; PCF over a disc of `shadowSoftness`
    // shadow-map texels.
    bool shadows = true;
    int shadowMapSize = 1024;
    float shadowSoftness = 1.5f;
};

// The work of one frame in shaded samples: pixels × supersample² × (importance IBL: samples).
// Frames above kMaxShadedSamplesPerFrame are refused (16 Gi: hours per frame on lavapipe).
inline uint64_t shadedSamplesPerFrame(const RenderSettings& r) {
    return uint64_t(r.width) * uint64_t(r.height) * uint64_t(r.supersample * r.supersample) *
           uint64_t(r.ibl == IblMode::Importance ? r.iblSamples : 1);
}
inline constexpr uint64_t kMaxShadedSamplesPerFrame = uint64_t(16) << 30;

// Sets every setting a quality preset decides (docs/shading.md): draft, default, final, thesis.
void applyQualityPreset(RenderSettings& settings, Quality quality);

// The thesis's ambient constant: its stand-in for the diffuse light it did not integrate.
constexpr float kThesisAmbient = 0.04f;

// The ambient term in effect: the scene's value if it gives one, else 0 when image-based light
// supplies diffuse light (adding more would create energy: a white furnace exceeds 1) and the
// thesis's 0.04 when it does not (render.ibl "off" or render.iblDiffuse false, the thesis's setup).
float effectiveAmbient(const RenderSettings& render);

// The `animation` block (docs/scene-format.md, Animation): which frames exist and what changes
// over them. Evaluated per frame by anim/frame_scene.h; nothing here needs a device.
enum class TrackInterpolation { Step, Linear, Smooth, Ease };  // Smooth = Catmull-Rom
enum class TurntableSubject { Camera, Models, Environment };

struct TrackKey {
    float frame = 0.0f;        // fractional frames allowed; "time" keys are stored as time × fps
    std::vector<float> value;  // one number, or the components of an array value
};

struct TrackDesc {
    std::string path;  // a --set path: "models[0].materials.Helmet.roughness"
    TrackInterpolation interpolation = TrackInterpolation::Linear;
    std::vector<TrackKey> keys;  // sorted by frame, at least one
    bool arrayValue = false;     // values written as [..] (else a single number)
    std::string where;           // "FILE:/animation/tracks/0" for error messages
};

struct TurntableDesc {
    TurntableSubject subject = TurntableSubject::Camera;
    float degrees = 360.0f;  // over `frames`: frame i turns degrees · i / frames
};

// Plays a glTF file's animations: `name` or `index`, or every animation of the model when neither.
struct GltfAnimationRef {
    int model = 0;
    std::optional<std::string> name;
    std::optional<int> index;
    std::string where;
};

struct AnimationDesc {
    bool present = false;      // the scene has an animation block
    std::optional<int> frames; // absent: the glTF clips' length at fps (else 1)
    float fps = 24.0f;
    // A still at this time (seconds): one image of what the sequence shows at frame time · fps
    // (glTF clips at `time`, tracks and turntable at that fractional frame).
    std::optional<float> time;
    std::optional<TurntableDesc> turntable;
    std::vector<TrackDesc> tracks;
    std::vector<GltfAnimationRef> gltf;
    // What tracks edit: the scene document (after --set) without its animation block, and the
    // search paths it was resolved with.
    std::shared_ptr<const nlohmann::json> document;
    std::vector<std::filesystem::path> searchPaths;
};

struct Scene {
    int version = 1;
    std::filesystem::path sourceFile;  // empty for the built-in default scene
    std::vector<ModelDesc> models;
    std::vector<LightDesc> lights;
    EnvironmentDesc environment;
    CameraDesc camera;
    RenderSettings render;
    AnimationDesc animation;
    std::vector<std::filesystem::path> outputs;  // default outputs; command-line -o wins
    // glTF buffer/image URIs may leave their model's folder; only from the command line, never
    // from the scene file (a hostile scene must not lift the policy for its own models).
    bool allowExternalPaths = false;
    // pbrender's cache folder for decoded glTF images (assets/decoded_image_cache.h); empty: none.
    // Set by the render command (--cache-dir, --no-cache), never by the scene file.
    std::filesystem::path imageCacheDir;
};

// The built-in default scene: the roughness × metallic sphere grid, studio environment, one
// point light, automatic camera. Needs no files.
Scene defaultScene();

}  // namespace pbr
