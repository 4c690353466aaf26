#include "anim/keyframes.h"

#include <algorithm>

namespace pbr::anim {

float easeInOut(float t) {
    return t * t * (3.0f - 2.0f * t);
}

namespace {

// Slope of component c at key i (per frame): central difference, one-sided at the ends.
float slope(const std::vector<TrackKey>& keys, size_t i, size_t c) {
    const size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, keys.size() - 1);
    return (keys[hi].value[c] - keys[lo].value[c]) / (keys[hi].frame - keys[lo].frame);
}

}  // namespace

std::vector<float> sampleTrack(const TrackDesc& track, float frame) {
    const std::vector<TrackKey>& keys = track.keys;
    if (frame <= keys.front().frame) return keys.front().value;
    if (frame >= keys.back().frame) return keys.back().value;
    // The segment [k, k+1] holding `frame`.
    const auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                                       [](float f, const TrackKey& key) { return f < key.frame; });
    const size_t k = size_t(next - keys.begin()) - 1;
    const TrackKey& a = keys[k];
    const TrackKey& b = keys[k + 1];
    const float span = b.frame - a.frame;
    const float t = (frame - a.frame) / span;
    std::vector<float> out(a.value.size());
    for (size_t c = 0; c < out.size(); ++c) {
        switch (track.interpolation) {
            case TrackInterpolation::Step:
                out[c] = a.value[c];
                break;
            case TrackInterpolation::Linear:
                out[c] = a.value[c] + (b.value[c] - a.value[c]) * t;
                break;
            case TrackInterpolation::Ease:
                out[c] = a.value[c] + (b.value[c] - a.value[c]) * easeInOut(t);
                break;
            case TrackInterpolation::Smooth: {
                const float t2 = t * t, t3 = t2 * t;
                const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t,
                            h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
                out[c] = h00 * a.value[c] + h10 * span * slope(keys, k, c) + h01 * b.value[c] +
                         h11 * span * slope(keys, k + 1, c);
                break;
            }
        }
    }
    return out;
}

}  // namespace pbr::anim
