// Versions of the image libraries linked into pbrender (`pbrender info`).
#include <OpenEXR/OpenEXRConfig.h>
#include <cstddef>
#include <cstdio>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>
#include <png.h>

#include "image/image_io.h"

namespace pbr {

CodecVersions imageCodecVersions() {
    return {png_get_libpng_ver(nullptr), std::to_string(JPEG_LIB_VERSION / 10) + "." + std::to_string(JPEG_LIB_VERSION % 10),
            OPENEXR_VERSION_STRING};
}

}  // namespace pbr
