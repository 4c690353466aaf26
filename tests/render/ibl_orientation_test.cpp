// Environment orientation: a synthetic environment whose colour encodes its direction,
// rgb = d·0.5 + 0.5 (so +X is (1, .5, .5), −X (0, .5, .5), +Y (.5, 1, .5), +Z (.5, .5, 1), …),
// written once as an equirectangular EXR and once as six cube-face EXRs. A mirror sphere (metallic
// 1, roughness 0, white) seen from +Z and a pure-background view toward +X must show, at every
// pixel, the colour of the direction that pixel sees — the view ray for the background, the
// mirror reflection r = reflect(ray, n) of the exact ray/sphere hit for the sphere — in both IBL
// modes, with and without environment rotation, for both inputs.
//
// Conventions under test (docs/environments.md):
// - panorama: u = 0.5 + atan2(d.z, d.x)/2π, v = acos(d.y)/π, row 0 = zenith;
// - six faces: each image is the Vulkan/GL face as is (row 0 = v = 0, column 0 = u = 0), written
//   here from the Vulkan spec's face-selection table, coded independently of cubeDirection();
// - rotation θ (EnvironmentDesc::rotationDeg) turns the environment by +θ about +Y, right-handed
//   (counter-clockwise seen from above): what the unrotated environment shows in direction e is
//   seen in world direction R_y(θ)·e, e.g. at θ = 90° the +X colour appears at world −Z and the
//   +Z colour at world +X. Equivalently the shaders look up R_y(−θ)·d
//   (environmentDirection() in shaders/shared/environment.glsl).
//
// Tolerance: 1° between the direction decoded from a pixel and the expected one. The cube is
// 128² (panorama 512 × 256: width / 4), a texel ≈ 0.7°; bilinear filtering of the non-linear
// map u,v ↦ d, and for the sphere the 128 × 64 tessellation's normals (the reflection doubles
// normal errors), stay well inside that. Sphere pixels with n·v < 0.3 are skipped: there the
// reflected direction sweeps tens of degrees per pixel and the mesh silhouette differs from the
// exact sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <string>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "environment/cube_faces.h"
#include "environment/cubemap.h"
#include "image/image_io.h"
#include "render_test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace pbr::test;

constexpr int kFace = 128;
constexpr float kMaxAngleDeg = 1.0f;

glm::vec3 encode(glm::vec3 d) { return glm::normalize(d) * 0.5f + 0.5f; }
glm::vec3 decode(glm::vec3 c) { return glm::normalize(c * 2.0f - 1.0f); }
float angleDeg(glm::vec3 a, glm::vec3 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// Vulkan spec, "Cube Map Face Selection": (s_c, t_c, m_a) per major axis; u = (s_c/|m_a| + 1)/2,
// v = (t_c/|m_a| + 1)/2. Inverted: the direction through (u, v) of each face.
glm::vec3 vulkanFaceDirection(int face, float u, float v) {
    const float sc = 2.0f * u - 1.0f, tc = 2.0f * v - 1.0f;
    switch (face) {
        case 0: return glm::normalize(glm::vec3(1.0f, -tc, -sc));   // +X: sc = −z, tc = −y
        case 1: return glm::normalize(glm::vec3(-1.0f, -tc, sc));   // −X: sc = +z, tc = −y
        case 2: return glm::normalize(glm::vec3(sc, 1.0f, tc));     // +Y: sc = +x, tc = +z
        case 3: return glm::normalize(glm::vec3(sc, -1.0f, -tc));   // −Y: sc = +x, tc = −z
        case 4: return glm::normalize(glm::vec3(sc, -tc, 1.0f));    // +Z: sc = +x, tc = −y
        default: return glm::normalize(glm::vec3(-sc, -tc, -1.0f)); // −Z: sc = −x, tc = −y
    }
}

struct Files {
    fs::path panorama;
    std::vector<fs::path> faces;
};

const Files& environmentFiles() {
    static std::once_flag once;
    static Files files;
    std::call_once(once, [] {
        const fs::path dir = fs::path(::testing::TempDir()) / ("pbrender_ibl_orientation_" + std::to_string(getpid()));
        fs::create_directories(dir / "faces");
        const pbr::ExrOptions full{.fullFloat = true};
        pbr::Image pano(4 * kFace, 2 * kFace);
        for (int y = 0; y < pano.height; ++y)
            for (int x = 0; x < pano.width; ++x) {
                const float phi = ((x + 0.5f) / pano.width - 0.5f) * 2.0f * std::numbers::pi_v<float>;  // u = 0.5 + atan2(z, x)/2π
                const float theta = (y + 0.5f) / pano.height * std::numbers::pi_v<float>;               // v = acos(y)/π
                const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
                const glm::vec3 c = encode(d);
                float* p = pano.at(x, y);
                p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
            }
        files.panorama = dir / "direction_panorama.exr";
        pbr::writeExr(files.panorama, pano, {}, full);
        const char* names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
        for (int face = 0; face < 6; ++face) {
            pbr::Image img(kFace, kFace);
            for (int y = 0; y < kFace; ++y)
                for (int x = 0; x < kFace; ++x) {
                    const glm::vec3 c = encode(vulkanFaceDirection(face, (x + 0.5f) / kFace, (y + 0.5f) / kFace));
                    float* p = img.at(x, y);
                    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
                }
            pbr::writeExr(dir / "faces" / (std::string(names[face]) + ".exr"), img, {}, full);
        }
        files.faces = pbr::findCubeFaceFiles(dir / "faces");
    });
    return files;
}

enum class Input { Panorama, Faces };
enum class View { Front, Side };  // Front: the mirror sphere seen from +Z; Side: background toward +X

struct OrientationCase {
    Input input;
    pbr::IblMode mode;
    float rotationDeg;
};

std::string caseName(const OrientationCase& c) {
    return std::string(c.input == Input::Panorama ? "Panorama" : "SixFaces") +
           (c.mode == pbr::IblMode::SplitSum ? "_SplitSum" : "_Importance") + "_Rot" +
           std::to_string(int(c.rotationDeg));
}
void PrintTo(const OrientationCase& c, std::ostream* os) { *os << caseName(c); }

pbr::Scene orientationScene(const OrientationCase& c, View view) {
    pbr::Scene scene = darkSphereScene(65);  // odd: the centre pixel's ray is the optical axis
    const Files& files = environmentFiles();
    if (c.input == Input::Panorama) {
        scene.environment.kind = pbr::EnvironmentKind::Panorama;
        scene.environment.file = files.panorama;
    } else {
        scene.environment.kind = pbr::EnvironmentKind::CubeFaces;
        scene.environment.faces = files.faces;
    }
    scene.environment.rotationDeg = c.rotationDeg;
    scene.environment.intensity = 1.0f;
    scene.render.ibl = c.mode;
    scene.render.iblSamples = 1;  // roughness 0: the one GGX sample is the mirror direction
    scene.render.prefilterSamples = 16;
    scene.render.background = pbr::BackgroundKind::Environment;
    if (view == View::Side) scene.camera.target = {1.0f, 0.0f, 4.0f};  // from (0, 0, 4) toward +X
    pbr::MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.0f;
    return scene;
}

// What the unrotated environment shows in world direction d under rotation θ: e = R_y(−θ)·d.
glm::vec3 environmentLookup(glm::vec3 d, float rotationDeg) {
    const glm::mat4 inverse = glm::rotate(glm::mat4(1.0f), glm::radians(-rotationDeg), glm::vec3(0.0f, 1.0f, 0.0f));
    return glm::vec3(inverse * glm::vec4(d, 0.0f));
}

struct Check {
    int checked = 0, bad = 0;
    float maxAngle = 0.0f;
};

// Every pixel against the direction it should see; returns statistics, adds failures.
Check checkEveryPixel(const pbr::Image& image, const pbr::Scene& scene, const std::string& what) {
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
    Check out;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Ray ray = pixelRay(cam, x, y, image.width, image.height);
            glm::vec3 world = ray.dir;
            if (const std::optional<glm::vec3> hit = sphereHit(cam, x, y, image.width, image.height)) {
                const glm::vec3 n = glm::normalize(*hit);
                if (glm::dot(n, -ray.dir) < 0.3f) continue;
                world = glm::reflect(ray.dir, n);
            }
            const glm::vec3 expected = environmentLookup(world, scene.environment.rotationDeg);
            const glm::vec3 got = decode(glm::vec3(pixel(image, x, y)));
            const float angle = angleDeg(got, expected);
            ++out.checked;
            out.maxAngle = std::max(out.maxAngle, angle);
            if (!(angle <= kMaxAngleDeg) && ++out.bad <= 5)
                ADD_FAILURE() << what << " pixel " << x << "," << y << ": sees direction " << got.x << "," << got.y
                              << "," << got.z << ", expected " << expected.x << "," << expected.y << ","
                              << expected.z << " (" << angle << "°)";
        }
    return out;
}

void expectColour(const pbr::Image& image, int x, int y, glm::vec3 expected, const std::string& what) {
    const glm::vec3 got(pixel(image, x, y));
    EXPECT_NEAR(got.r, expected.r, 0.02f) << what << " pixel " << x << "," << y;
    EXPECT_NEAR(got.g, expected.g, 0.02f) << what << " pixel " << x << "," << y;
    EXPECT_NEAR(got.b, expected.b, 0.02f) << what << " pixel " << x << "," << y;
}

class IblOrientation : public ::testing::TestWithParam<OrientationCase> {};

TEST_P(IblOrientation, PixelsShowTheColourOfTheirDirection) {
    const OrientationCase c = GetParam();
    const bool rotated = c.rotationDeg != 0.0f;
    // Named pixels (65², camera at (0, 0, 4)). Front view: the centre pixel is the sphere's
    // vertex (0, 0, 1), which mirrors the view ray back, r = −v = +Z.
    const pbr::Scene front = orientationScene(c, View::Front);
    const pbr::Image frontImage = render(front);
    // Rotation 0: +Z → (.5, .5, 1). Rotation 90: world +Z shows the environment's −X (0, .5, .5).
    expectColour(frontImage, 32, 32, rotated ? glm::vec3(0.0f, 0.5f, 0.5f) : glm::vec3(0.5f, 0.5f, 1.0f),
                 caseName(c) + " sphere centre");
    // Top-centre background pixel: a view ray ~17° above −Z. Unrotated −Z: blue 0; rotated 90°,
    // world −Z shows the environment's +X: red 1.
    const glm::vec3 top(pixel(frontImage, 32, 0));
    if (rotated) EXPECT_GT(top.r, 0.95f) << "world −Z should show the environment's +X after rotating 90°";
    else EXPECT_LT(top.b, 0.05f) << "world −Z should show the environment's −Z";
    EXPECT_GT(top.g, 0.6f) << "a ray above the horizon must see y > 0";
    // Side view, centre pixel looks along world +X: unrotated (1, .5, .5); rotated 90°, the
    // environment's +Z, (.5, .5, 1).
    const pbr::Scene side = orientationScene(c, View::Side);
    const pbr::Image sideImage = render(side);
    expectColour(sideImage, 32, 32, rotated ? glm::vec3(0.5f, 0.5f, 1.0f) : glm::vec3(1.0f, 0.5f, 0.5f),
                 caseName(c) + " side centre");
    // Screen right in the side view is world +Z (camera right = forward × up = +X × +Y): the right
    // edge (z ≈ +0.3) is bluer than the left unrotated; rotated 90°, world d shows the
    // environment's (−d.z, d.y, d.x), so the right edge is less red than the left.
    const glm::vec4 left = pixel(sideImage, 0, 32), right = pixel(sideImage, 64, 32);
    if (rotated) EXPECT_GT(left.r - right.r, 0.2f);
    else EXPECT_GT(right.b - left.b, 0.2f);

    const Check f = checkEveryPixel(frontImage, front, caseName(c) + " front");
    const Check s = checkEveryPixel(sideImage, side, caseName(c) + " side");
    std::printf("[orientation] %-28s front %d px max %.2f°, side %d px max %.2f°\n", caseName(c).c_str(), f.checked,
                f.maxAngle, s.checked, s.maxAngle);
    EXPECT_EQ(f.bad + s.bad, 0);
    EXPECT_GT(f.checked, 3000);
    EXPECT_EQ(s.checked, 65 * 65);
}

std::vector<OrientationCase> orientationCases() {
    std::vector<OrientationCase> cases;
    for (Input input : {Input::Panorama, Input::Faces})
        for (pbr::IblMode mode : {pbr::IblMode::Importance, pbr::IblMode::SplitSum})
            for (float rot : {0.0f, 90.0f}) cases.push_back({input, mode, rot});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(IblInputs, IblOrientation, ::testing::ValuesIn(orientationCases()),
                         [](const auto& p) { return caseName(p.param); });

// The hand-written Vulkan face table used for the face files agrees with the environment module's
// cubeDirection() (so the six-face files and the loader mean the same faces).
TEST(IblOrientationSetup, FaceTableMatchesCubeDirection) {
    for (int face = 0; face < 6; ++face)
        for (float u : {0.1f, 0.5f, 0.8f})
            for (float v : {0.2f, 0.5f, 0.9f})
                EXPECT_LT(angleDeg(vulkanFaceDirection(face, u, v), pbr::cubeDirection(face, u, v)), 1e-3f)
                    << "face " << face << " u " << u << " v " << v;
}

// Panorama and six-face inputs of the same environment render the same image.
TEST(IblOrientationAgreement, PanoramaAndSixFacesRenderAlike) {
    for (float rot : {0.0f, 90.0f}) {
        const OrientationCase pano{Input::Panorama, pbr::IblMode::Importance, rot};
        const OrientationCase faces{Input::Faces, pbr::IblMode::Importance, rot};
        for (View view : {View::Front, View::Side}) {
            const pbr::Scene scene = orientationScene(pano, view);
            const pbr::Image a = render(scene), b = render(orientationScene(faces, view));
            const pbr::CameraMatrices cam = cameraOf(scene, a.width, a.height);
            float maxDiff = 0.0f;
            int compared = 0;
            for (int y = 0; y < a.height; ++y)
                for (int x = 0; x < a.width; ++x) {
                    const Ray ray = pixelRay(cam, x, y, a.width, a.height);
                    if (const auto hit = sphereHit(cam, x, y, a.width, a.height))
                        if (glm::dot(glm::normalize(*hit), -ray.dir) < 0.3f) continue;
                    ++compared;
                    for (int ch = 0; ch < 3; ++ch) maxDiff = std::max(maxDiff, std::fabs(a.at(x, y)[ch] - b.at(x, y)[ch]));
                }
            std::printf("[orientation] panorama vs faces rot %g view %d: %d px, max |diff| %.2e\n", rot, int(view),
                        compared, maxDiff);
            EXPECT_LT(maxDiff, 0.02f) << "rotation " << rot << " view " << int(view);
            EXPECT_GT(compared, 3000);
        }
    }
}

}  // namespace
