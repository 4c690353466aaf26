// Keyframed scene tracks: the value of a track at a (fractional) frame. Pure functions, no device.
#pragma once

#include <vector>

#include "scene/scene.h"

namespace pbr::anim {

// The smooth ease-in/ease-out weight 3t² − 2t³ of t in [0, 1].
float easeInOut(float t);

// The track's value at `frame`: held constant before the first and after the last key; between
// keys by its interpolation — step (the earlier key), linear, ease (linear in easeInOut(t)) or
// smooth (Catmull-Rom: a cubic Hermite curve whose tangent at a key is the slope between its
// neighbours, one-sided at the ends; it passes through every key).
std::vector<float> sampleTrack(const TrackDesc& track, float frame);

}  // namespace pbr::anim
