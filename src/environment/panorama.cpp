#include "environment/panorama.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "environment/cube_fill.h"
#include "shared/constants.h"

namespace pbr {

using shader::kPi;

glm::vec2 panoramaUv(glm::vec3 d) {
    const float u = 0.5f + std::atan2(d.z, d.x) / (2.0f * kPi);
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
    return {u, v};
}

glm::vec3 panoramaDirection(glm::vec2 uv) {
    const float phi = (uv.x - 0.5f) * 2.0f * kPi, theta = uv.y * kPi;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::vec3 samplePanorama(const Image& image, glm::vec2 uv) {
    const int w = image.width, h = image.height;
    const float fx = uv.x * float(w) - 0.5f, fy = uv.y * float(h) - 0.5f;
    const float x0f = std::floor(fx), y0f = std::floor(fy);
    const float tx = fx - x0f, ty = fy - y0f;
    // Wrap in u (longitude is periodic); clamp in v (the poles).
    const int x0 = ((int(x0f) % w) + w) % w, x1 = (x0 + 1) % w;
    const int y0 = std::clamp(int(y0f), 0, h - 1), y1 = std::clamp(int(y0f) + 1, 0, h - 1);
    const auto rgb = [&](int x, int y) {
        const float* p = image.at(x, y);
        return glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(rgb(x0, y0), rgb(x1, y0), tx), glm::mix(rgb(x0, y1), rgb(x1, y1), tx),
                    ty);
}

namespace {

// A panorama prepared for area sampling: per row, running sums of RGB along u, so the mean over
// any span of longitudes is two lookups. Toward the poles a row spans only 2π·sin θ, so a cube
// texel there covers many of its pixels; averaging the span it covers (instead of point-sampling
// a few) keeps small bright features, such as lamps overhead, at their true energy.
class RowSums {
public:
    explicit RowSums(const Image& image) : width_(image.width), height_(image.height) {
        sums_.resize(size_t(height_) * (width_ + 1));
        for (int y = 0; y < height_; ++y) {
            glm::dvec3* row = &sums_[size_t(y) * (width_ + 1)];
            row[0] = glm::dvec3(0.0);
            for (int x = 0; x < width_; ++x) {
                const float* p = image.at(x, y);
                row[x + 1] = row[x] + glm::dvec3(p[0], p[1], p[2]);
            }
        }
    }

    // Mean over longitudes [u − span/2, u + span/2] (span in u units, at least one pixel, at most
    // the whole row) at latitude v, linear between row centres. A span of one pixel over
    // piecewise-constant pixels is exactly linear interpolation, so at the equator this is the
    // bilinear lookup.
    glm::vec3 mean(glm::vec2 uv, double span) const {
        const double fy = uv.y * height_ - 0.5;
        const int y0 = std::clamp(int(std::floor(fy)), 0, height_ - 1), y1 = std::min(y0 + 1, height_ - 1);
        const double ty = std::clamp(fy - std::floor(fy), 0.0, 1.0);
        const double width = std::clamp(span * width_, 1.0, double(width_));
        const double x0 = uv.x * width_ - width * 0.5;
        const glm::dvec3 a = rowSum(y0, x0, x0 + width), b = rowSum(y1, x0, x0 + width);
        return glm::vec3((a + (b - a) * ty) / width);
    }

private:
    // Σ of row y over pixel coordinates [x0, x1), wrapping in x, pixels constant over [i, i + 1).
    glm::dvec3 rowSum(int y, double x0, double x1) const {
        const double offset = std::floor(x0 / width_) * width_;  // bring x0 into [0, width)
        x0 -= offset;
        x1 -= offset;
        return prefix(y, x1) - prefix(y, x0);
    }
    // Σ over [0, x) for x in [0, 2·width): the running sum, interpolated within a pixel.
    glm::dvec3 prefix(int y, double x) const {
        const glm::dvec3* row = &sums_[size_t(y) * (width_ + 1)];
        const glm::dvec3 whole = row[width_];
        glm::dvec3 base(0.0);
        if (x >= width_) {
            base = whole;
            x -= width_;
        }
        const int i = std::clamp(int(std::floor(x)), 0, width_ - 1);
        return base + row[i] + (row[i + 1] - row[i]) * (x - i);
    }

    int width_, height_;
    std::vector<glm::dvec3> sums_;
};

}  // namespace

void panoramaToCube(const Image& image, Cubemap& cube) {
    PBR_CHECK(image.width >= 2 && image.height >= 1 && image.channels == 4,
              "panorama " + std::to_string(image.width) + "x" + std::to_string(image.height));
    const RowSums rows(image);
    const int size = cube.size;
    const double latitudePitch = kPi / image.height;
    // Points per texel axis: the panorama's rows must be sampled finer than their own pitch;
    // along a row each point averages the span of longitudes its share of the texel covers.
    const auto pointsPerAxis = [&](int, int x, int y) {
        return std::clamp(int(std::ceil(2.0 * std::sqrt(texelSolidAngle(size, x, y)) / latitudePitch)), 1, 16);
    };
    fillCubeFromDirections(cube, pointsPerAxis, [&](glm::vec3 d, float pointAngle) {
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - double(d.y) * d.y));
        return rows.mean(panoramaUv(d), pointAngle / (2.0 * kPi * std::max(sinTheta, 1e-6)));
    });
}

}  // namespace pbr
