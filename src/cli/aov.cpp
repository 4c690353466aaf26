#include "cli/aov.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "scene/scene_enums.h"

namespace pbr::cli {

std::vector<DebugView> parseAovList(const std::string& list) {
    std::vector<DebugView> views;
    std::stringstream in(list);
    std::string name;
    while (std::getline(in, name, ',')) {
        const std::optional<DebugView> view = enumFromName(debugViewNames(), name);
        if (!view || *view == DebugView::Final) {
            std::string allowed;
            for (const std::string& n : enumNames(debugViewNames()))
                if (n != "final") allowed += (allowed.empty() ? "" : ", ") + n;
            throw InputError("--aov " + list, "unknown AOV '" + name + "'; allowed: " + allowed);
        }
        // Twice the same view would write two sets of identically named EXR channels.
        if (std::find(views.begin(), views.end(), *view) != views.end())
            throw InputError("--aov " + list, "AOV '" + name + "' is listed twice");
        views.push_back(*view);
    }
    return views;
}

AovImage combineAovs(const Image& final, const std::vector<DebugView>& aovs, const std::vector<Image>& views,
                     const CameraMatrices& camera) {
    AovImage out;
    out.names = {"R", "G", "B", "A"};
    for (DebugView view : aovs) {
        const std::string name = enumName(debugViewNames(), view);
        if (view == DebugView::Normal) out.names.insert(out.names.end(), {"N.X", "N.Y", "N.Z"});
        else if (view == DebugView::Depth) out.names.push_back("Z");
        else out.names.insert(out.names.end(), {name + ".R", name + ".G", name + ".B"});
    }
    const int channels = int(out.names.size());
    out.image = Image(final.width, final.height, channels);
    for (int y = 0; y < final.height; ++y) {
        for (int x = 0; x < final.width; ++x) {
            float* dst = out.image.at(x, y);
            const float* src = final.at(x, y);
            for (int c = 0; c < 4; ++c) dst[c] = src[c];
            int channel = 4;
            for (size_t i = 0; i < aovs.size(); ++i) {
                const float* v = views[i].at(x, y);
                const float coverage = v[3];
                // Views are premultiplied by coverage like the final image; un-premultiply data.
                auto value = [&](int c) { return coverage > 0.0f ? v[c] / coverage : 0.0f; };
                if (aovs[i] == DebugView::Normal) {
                    for (int c = 0; c < 3; ++c) dst[channel++] = coverage > 0.0f ? value(c) * 2.0f - 1.0f : 0.0f;
                } else if (aovs[i] == DebugView::Depth) {
                    dst[channel++] = coverage > 0.0f
                                         ? camera.nearPlane + value(0) * (camera.farPlane - camera.nearPlane)
                                         : std::numeric_limits<float>::infinity();
                } else {
                    for (int c = 0; c < 3; ++c) dst[channel++] = v[c];
                }
            }
        }
    }
    return out;
}

}  // namespace pbr::cli
