// Panorama → cube resampling conserves light, everywhere including the poles, for every shared
// panorama. Radiance integrated over solid angle must agree between the panorama (each pixel
// weighted by its exact solid angle (2π/W)(cos θ0 − cos θ1)) and the cube pbrender builds at the
// face size it uses (width / 4; each texel weighted by its exact solid angle):
// - over the whole sphere, and
// - toward each pole, with the smooth weight max(0, ±y)^16 (a cap of ≈ 20°), where a panorama row
//   packs its whole width into a small circle and point-sampling one direction per cube texel
//   misses small bright lamps (royal_esplanade's reach 5·10⁴): it kept 85% of the light looking up.
// Tolerance 1%: resampling by area leaves only the bilinear reconstruction's blur at the edges of
// bright features and the weight's variation across a texel (≈ 0.1% each, measured below 0.5%).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "env_test_util.h"
#include "environment/cubemap.h"
#include "environment/texel_check.h"
#include "image/image_io.h"

namespace pbr {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct Energy {
    double total = 0.0, up = 0.0, down = 0.0;  // ∫ L dω, and ∫ L w dω / ∫ w dω toward ±Y
};

double poleWeight(double y) { return std::pow(std::max(0.0, y), 16.0); }

double luminance(const float* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

Energy panoramaEnergy(const Image& pano) {
    Energy e;
    double wUp = 0.0, wDown = 0.0;
    for (int y = 0; y < pano.height; ++y) {
        const double t0 = y * kPi / pano.height, t1 = (y + 1) * kPi / pano.height;
        const double omega = (2.0 * kPi / pano.width) * (std::cos(t0) - std::cos(t1));
        const double dirY = std::cos((y + 0.5) * kPi / pano.height);  // row centre: v = acos(y)/π
        for (int x = 0; x < pano.width; ++x) {
            const double l = luminance(pano.at(x, y));
            e.total += l * omega;
            e.up += l * omega * poleWeight(dirY);
            e.down += l * omega * poleWeight(-dirY);
        }
        wUp += pano.width * omega * poleWeight(dirY);
        wDown += pano.width * omega * poleWeight(-dirY);
    }
    e.up /= wUp;
    e.down /= wDown;
    return e;
}

Energy cubeEnergy(const Cubemap& cube) {
    Energy e;
    double wUp = 0.0, wDown = 0.0;
    const int s = cube.size;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < s; ++y)
            for (int x = 0; x < s; ++x) {
                const double omega = texelSolidAngle(s, x, y);
                const double dirY = cubeDirection(face, (x + 0.5f) / s, (y + 0.5f) / s).y;
                const double l = luminance(cubeTexel(cube, 0, face, x, y));
                e.total += l * omega;
                e.up += l * omega * poleWeight(dirY);
                e.down += l * omega * poleWeight(-dirY);
                wUp += omega * poleWeight(dirY);
                wDown += omega * poleWeight(-dirY);
            }
    e.up /= wUp;
    e.down /= wDown;
    return e;
}

TEST(PanoramaEnergy, CubeKeepsThePanoramasLightIncludingThePoles) {
    const fs::path root = test::environmentsRoot();
    PBR_REQUIRE_ENVIRONMENTS(root);
    int count = 0;
    for (const auto& entry : fs::directory_iterator(root)) {
        if (entry.path().extension() != ".hdr") continue;
        Image pano = readImage(entry.path());
        sanitizeEnvironmentImage(pano, entry.path());
        EnvironmentDesc env;
        env.kind = EnvironmentKind::Panorama;
        env.file = entry.path();
        const Cubemap cube = buildEnvironmentCubemap(env, pano.width / 4);
        const Energy want = panoramaEnergy(pano), got = cubeEnergy(cube);
        const std::string name = entry.path().filename().string();
        std::printf("[panorama energy] %-28s total %.4f  up %.4f  down %.4f (cube / panorama)\n", name.c_str(),
                    got.total / want.total, got.up / want.up, got.down / want.down);
        EXPECT_NEAR(got.total / want.total, 1.0, 0.01) << name;
        EXPECT_NEAR(got.up / want.up, 1.0, 0.01) << name << ": toward +Y (zenith)";
        EXPECT_NEAR(got.down / want.down, 1.0, 0.01) << name << ": toward −Y (nadir)";
        ++count;
    }
    EXPECT_GE(count, 17);
}

}  // namespace
}  // namespace pbr
