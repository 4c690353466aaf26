#include "image/filtered_downsample.h"

#include <string>

#include "core/error.h"
#include "image/oiio_plugin.h"

namespace pbr {

void filteredDownsample(const float* src, int srcWidth, int srcHeight, int factor, std::string_view filter,
                        float filterWidth, float* dst) {
    PBR_CHECK(factor >= 1 && srcWidth % factor == 0 && srcHeight % factor == 0,
              "filteredDownsample: the size must be a multiple of the factor");
    std::string error;
    if (!oiio::plugin().resize(src, srcWidth, srcHeight, dst, srcWidth / factor, srcHeight / factor,
                               std::string(filter).c_str(), filterWidth, error))
        throw RenderError("supersample filter '" + std::string(filter) + "': " + error);
}

}  // namespace pbr
