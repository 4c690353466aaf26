// CPU-side model data: what a glTF file (or a built-in generator) turns into before any GPU
// upload. Plain value types, no Vulkan, so loading is testable without a device.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pbr {

// One interleaved vertex; the layout the GPU vertex buffer uses (see shaders/pbr.vert).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz tangent, w = bitangent sign (±1)
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    glm::vec4 color{1.0f};  // COLOR_0, linear RGBA; multiplies base colour
};

// Decoded pixels of one glTF image (8-bit RGBA, rows top to bottom, as stored in the file).
// Colour space is decided by use: base colour and emissive are sRGB, the rest linear.
struct ImageData {
    std::string name;  // file name or "images[3]"
    int width = 0;
    int height = 0;
    // width * height * 4. A renderer told to (Renderer::releaseTexelsAfterUpload) empties it once
    // the texture is on the device: then it is only a copy of what the device holds, hence mutable.
    mutable std::vector<uint8_t> rgba;
};

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };

struct Sampler {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    bool mipmaps = true;  // min filter uses mipmaps (glTF *_MIPMAP_* modes and the default)
    Filter mipFilter = Filter::Linear;
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
};

// KHR_texture_transform: uv' = translate(offset) * rotate(rotation) * scale(scale) * uv.
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;  // radians, counter-clockwise in UV space as the extension defines
    glm::vec2 scale{1.0f};
    std::optional<int> texCoord;  // the extension's own texCoord override
    glm::mat3 matrix() const;     // the 3x3 UV transform
};

// A material slot's texture: which image, which sampler, which UV set.
struct TextureSlot {
    int image = -1;  // index into Model::images; -1 = no texture
    int sampler = -1;  // index into Model::samplers; -1 = glTF default sampler
    int texCoord = 0;  // 0 or 1 (after KHR_texture_transform's override)
    TextureTransform transform;
    bool present() const { return image >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

// glTF 2.0 metallic-roughness material (defaults are the glTF defaults).
struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    TextureSlot baseColor, metallicRoughness, normal, occlusion, emissive;

    // KHR_materials_* layers (docs/gltf-support.md); each default leaves the core material as is.
    bool unlit = false;  // KHR_materials_unlit: base colour is the output radiance
    float ior = 1.5f;    // KHR_materials_ior: dielectric F0 = ((ior − 1)/(ior + 1))² (0.04 at 1.5)
    struct Specular {    // KHR_materials_specular: strength (texture alpha) and F0 colour (texture rgb)
        float factor = 1.0f;
        glm::vec3 colorFactor{1.0f};
        TextureSlot texture, colorTexture;
    } specular;
    struct Clearcoat {  // KHR_materials_clearcoat: a GGX coat of IOR 1.5 over everything else
        float factor = 0.0f;
        float roughnessFactor = 0.0f;
        float normalScale = 1.0f;
        TextureSlot texture, roughnessTexture, normalTexture;  // texture .r, roughness .g
    } clearcoat;
    struct Sheen {  // KHR_materials_sheen: Charlie sheen over the base, albedo-scaled
        glm::vec3 colorFactor{0.0f};
        float roughnessFactor = 0.0f;
        TextureSlot colorTexture, roughnessTexture;  // colour .rgb, roughness .a
    } sheen;
    struct Anisotropy {  // KHR_materials_anisotropy: GGX stretched along a tangent-space direction
        float strength = 0.0f;
        float rotation = 0.0f;  // radians, counter-clockwise from the tangent
        TextureSlot texture;    // .rg direction in [-1, 1] (tangent space), .b strength
    } anisotropy;
    struct Transmission {  // KHR_materials_transmission: the dielectric's diffuse becomes refraction
        float factor = 0.0f;
        TextureSlot texture;  // .r × factor
    } transmission;
    struct Volume {  // KHR_materials_volume: a refracting, absorbing interior (with transmission)
        float thicknessFactor = 0.0f;  // model-space thickness; 0 = thin-walled
        TextureSlot thicknessTexture;  // .g × thickness factor
        float attenuationDistance = std::numeric_limits<float>::infinity();  // no absorption
        glm::vec3 attenuationColor{1.0f};  // what remains of white light after attenuationDistance
    } volume;
    bool transmissive() const { return transmission.factor > 0.0f; }
    struct Iridescence {  // KHR_materials_iridescence: a thin dielectric film over the base
        float factor = 0.0f;
        float ior = 1.3f;                       // the film's IOR
        float thicknessMinimum = 100.0f;        // nm, at thickness texture .g = 0
        float thicknessMaximum = 400.0f;        // nm, at .g = 1 (and without the texture)
        TextureSlot texture, thicknessTexture;  // factor .r, thickness .g
    } iridescence;
    struct Height {  // parallax occlusion mapping (not glTF: the scene override heightTexture)
        float scale = 0.02f;  // relief depth in UV units (0.02: a 50th of the texture's width)
        TextureSlot texture;  // .r height: 1 (white) = the surface, 0 = `scale` below it
    } height;
};

// JOINTS_n/WEIGHTS_n of a skinned primitive: `sets` groups of four influences per vertex
// (JOINTS_0/WEIGHTS_0, and JOINTS_1/WEIGHTS_1 when present), vertex v's set s at [v * sets + s].
struct SkinInfluences {
    int sets = 0;  // 0 (not skinned), 1 or 2
    std::vector<glm::uvec4> joints;  // indices into the skin's joints
    std::vector<glm::vec4> weights;
    uint32_t maxJoint = 0;  // largest joint index with a non-zero weight (checked against the skin)
};

// One morph target's deltas per vertex; an attribute the target lacks is empty.
struct MorphTarget {
    std::vector<glm::vec3> position, normal, tangent;
};

// How a primitive's index list is drawn. glTF's strips, fans and loops are expanded on load, so
// only lists remain: triangles (3 indices each), line segments (2 each) and points (1 each).
enum class Topology { Triangles, Lines, Points };

// A triangle, line or point list ready for upload; strips, fans and loops are already expanded.
struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // a `topology` list, every index < vertices.size()
    Topology topology = Topology::Triangles;
    // False for points and lines without NORMAL: glTF recommends drawing them unlit, as base
    // colour + emissive (triangles without NORMAL get flat normals instead and stay lit).
    bool lit = true;
    int material = -1;              // index into Model::materials; -1 = glTF default material
    // KHR_materials_variants: the material of each of Model::variants (nullopt: `material`).
    std::vector<std::optional<int>> variantMaterials;
    bool hasTangents = false;       // tangents supplied or generated (needed for normal maps)
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // object space, undeformed
    SkinInfluences skin;               // per vertex, parallel to `vertices`
    std::vector<MorphTarget> targets;  // every primitive of a mesh has the same number
    bool deformable() const { return skin.sets > 0 || !targets.empty(); }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> weights;  // the mesh's default morph weights (one per target; zeros if absent)
};

// A glTF skin: joint nodes and their inverse bind matrices (identity when the file has none).
struct Skin {
    std::string name;
    std::vector<int> joints;  // indices into Model::nodes
    std::vector<glm::mat4> inverseBind;
    int skeleton = -1;  // informational: joint matrices use world matrices, as the spec says
};

// A mesh placed in the world by the flattened node hierarchy.
struct MeshInstance {
    int mesh = 0;
    glm::mat4 world{1.0f};  // node chain composed (· local); may have a negative determinant (mirror)
    std::string nodeName;
    int node = -1;  // index into Model::nodes (-1: built-in models, which have no node graph)
    glm::mat4 local{1.0f};  // EXT_mesh_gpu_instancing: this instance's transform under its node
    // Deformation at the current pose (src/assets/deform.h). A skinned instance's `world` is the
    // identity: its joint matrices place it (the spec ignores the skinned node's own transform).
    int skin = -1;                         // index into Model::skins
    std::vector<glm::mat4> joints;         // world(joint) · inverseBind, one per skin joint
    std::vector<float> weights;            // morph weights (node, else mesh defaults, or animated)
    bool posedBounds = false;              // posedMin/Max hold the deformed mesh's bounds
    glm::vec3 posedMin{0.0f}, posedMax{0.0f};  // in the model's space (world already applied)
    bool deformed() const { return skin >= 0 || !weights.empty(); }
};

// A glTF node as the file defines it, kept so animations can re-pose the hierarchy at any time.
struct Node {
    std::string name;
    int parent = -1;
    std::vector<int> children;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix;  // when set, replaces T·R·S (glTF forbids animating it)
    int mesh = -1;
    int skin = -1;
    std::vector<float> weights;  // the node's morph weights (empty: the mesh's defaults)
};

// T·R·S of `translation`, `rotation`, `scale` (or `matrix` when set): the node's local transform.
glm::mat4 trsMatrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale);
glm::mat4 localMatrix(const Node& node);

// One glTF animation channel with its sampler's data, decoded to float.
enum class AnimationPath { Translation, Rotation, Scale, Weights };
enum class AnimationInterpolation { Step, Linear, CubicSpline };

struct AnimationChannel {
    int node = 0;
    AnimationPath path = AnimationPath::Translation;
    AnimationInterpolation interpolation = AnimationInterpolation::Linear;
    std::vector<float> times;   // seconds, strictly increasing
    std::vector<float> values;  // per key `components` floats (×3 for CUBICSPLINE: in, value, out)
    int components = 3;         // 3 (T, S), 4 (R: x y z w), morph-target count (weights)
};

struct Animation {
    std::string name;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f;  // last key time over all channels
};

enum class LightType { Point, Directional, Spot };

// KHR_lights_punctual light, already placed in the world. Units as the extension defines:
// point/spot intensity in candela (lm/sr), directional in lux (lm/m²).
struct PunctualLight {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // 0 = infinite
    float innerConeAngle = 0.0f;          // radians
    float outerConeAngle = 0.78539816f;   // radians (π/4)
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the direction light travels, world space
    int node = -1;  // the node carrying it (index into Model::nodes)
};

struct Camera {
    std::string name;
    bool perspective = true;
    float yfov = 0.8f;  // radians (perspective)
    float aspectRatio = 0.0f;  // 0 = not given
    float xmag = 1.0f, ymag = 1.0f;  // orthographic
    float znear = 0.01f, zfar = 0.0f;  // zfar 0 = infinite
    glm::mat4 world{1.0f};  // camera-to-world (looks down its local -Z, +Y up)
    int node = -1;  // the node carrying it (index into Model::nodes)
};

struct Model {
    std::filesystem::path source;  // file it came from, or "builtin:<name>"
    std::vector<std::filesystem::path> files;  // every file read: the glTF, its buffers and images
    std::vector<Mesh> meshes;
    std::vector<MeshInstance> instances;
    std::vector<Material> materials;
    std::vector<ImageData> images;
    std::vector<Sampler> samplers;
    std::vector<PunctualLight> lights;
    std::vector<Camera> cameras;
    std::vector<Node> nodes;          // the file's node graph (empty for built-in models)
    std::vector<Skin> skins;
    std::vector<Animation> animations;
    std::vector<std::string> variants;  // KHR_materials_variants names, in the file's order
    std::vector<std::string> warnings;  // e.g. used-but-unsupported extensions (one line)

    // World-space bounds over all instances; min > max when there is no geometry.
    glm::vec3 boundsMin() const;
    glm::vec3 boundsMax() const;
    size_t triangleCount() const;
};

}  // namespace pbr
