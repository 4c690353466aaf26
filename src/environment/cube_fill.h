// Filling level 0 of a cube map from a function of direction, supersampled, faces in parallel.
#pragma once

#include <algorithm>
#include <cmath>
#include <thread>
#include <type_traits>
#include <vector>

#include "environment/cubemap.h"

namespace pbr {

// Texel = solid-angle-weighted mean of radiance(direction) over ss×ss points spread evenly over
// the texel, ss = samplesPerAxis(face, x, y) ≥ 1. The weights (the cube's area element
// (1 + s² + t²)^(−3/2) at each point) make the mean the texel's true average over its solid angle.
// `radiance` is called as radiance(direction) or, if it takes one, radiance(direction, angle) with
// the angular spacing of the points (√(texel solid angle) / ss), for sources that filter.
// `radiance` and `samplesPerAxis` must be safe to call from several threads at once.
template <typename Radiance, typename SamplesPerAxis>
void fillCubeFromDirections(Cubemap& cube, const SamplesPerAxis& samplesPerAxis, const Radiance& radiance) {
    const int s = cube.size;
    const auto fillFace = [&](int face) {
        for (int y = 0; y < s; ++y) {
            for (int x = 0; x < s; ++x) {
                const int ss = std::max(1, int(samplesPerAxis(face, x, y)));
                constexpr bool kFilters = std::is_invocable_v<Radiance, glm::vec3, float>;
                float pointAngle = 0.0f;
                if constexpr (kFilters) pointAngle = float(std::sqrt(texelSolidAngle(s, x, y))) / float(ss);
                glm::vec3 sum(0.0f);
                float weights = 0.0f;
                for (int j = 0; j < ss; ++j) {
                    const float v = (float(y) + (float(j) + 0.5f) / float(ss)) / float(s);
                    for (int i = 0; i < ss; ++i) {
                        const float u = (float(x) + (float(i) + 0.5f) / float(ss)) / float(s);
                        const float sc = 2.0f * u - 1.0f, tc = 2.0f * v - 1.0f;
                        const float r2 = 1.0f + sc * sc + tc * tc;
                        const float w = 1.0f / (r2 * std::sqrt(r2));
                        if constexpr (kFilters) sum += w * radiance(cubeDirection(face, u, v), pointAngle);
                        else sum += w * radiance(cubeDirection(face, u, v));
                        weights += w;
                    }
                }
                float* t = cubeTexel(cube, 0, face, x, y);
                const glm::vec3 c = sum / weights;
                t[0] = c.x, t[1] = c.y, t[2] = c.z, t[3] = 1.0f;
            }
        }
    };
    // Small cubes are not worth a thread start.
    const int workers = s < 64 ? 1 : int(std::clamp(std::thread::hardware_concurrency(), 1u, 6u));
    if (workers == 1) {
        for (int face = 0; face < 6; ++face) fillFace(face);
        return;
    }
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
        threads.emplace_back([&, w] {
            for (int face = w; face < 6; face += workers) fillFace(face);
        });
    }
    for (std::thread& t : threads) t.join();
}

// The same with ss×ss points in every texel.
template <typename Radiance>
void fillCubeFromDirections(Cubemap& cube, int ss, const Radiance& radiance) {
    fillCubeFromDirections(cube, [ss](int, int, int) { return ss; }, radiance);
}

}  // namespace pbr
