// Arbitrary output variables: extra EXR channels holding debug views of the same frame.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace pbr::cli {

// Parses "--aov basecolor,normal,depth" (debug-view names, not "final"). Throws InputError.
std::vector<DebugView> parseAovList(const std::string& list);

struct AovImage {
    Image image;                    // RGBA of the final view, then the AOV channels
    std::vector<std::string> names; // EXR channel names: R G B A, basecolor.R/G/B, N.X/Y/Z, Z, ...
};

// Combines the final image with one rendered image per AOV (same order as `aovs`). Normals are
// stored in [-1, 1] as N.X/N.Y/N.Z; depth as camera distance in scene units (Z), the standard
// EXR names; other views as <view>.R/G/B.
AovImage combineAovs(const Image& final, const std::vector<DebugView>& aovs, const std::vector<Image>& views,
                     const CameraMatrices& camera);

}  // namespace pbr::cli
