#include "image/filtered_downsample.h"

#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"

namespace pbr {

void filteredDownsample(const float* src, int srcWidth, int srcHeight, int factor, std::string_view filter,
                        float filterWidth, float* dst) {
    PBR_CHECK(factor >= 1 && srcWidth % factor == 0 && srcHeight % factor == 0,
              "filteredDownsample: the size must be a multiple of the factor");
    using OIIO::ImageBuf, OIIO::ImageSpec, OIIO::TypeDesc;
    // Both buffers wrap the caller's memory: no copies.
    const ImageBuf in(ImageSpec(srcWidth, srcHeight, 4, TypeDesc::FLOAT), const_cast<float*>(src));
    ImageBuf out(ImageSpec(srcWidth / factor, srcHeight / factor, 4, TypeDesc::FLOAT), dst);
    if (!OIIO::ImageBufAlgo::resize(out, in, filter, filterWidth))
        throw RenderError("supersample filter '" + std::string(filter) + "': " + out.geterror());
}

}  // namespace pbr
