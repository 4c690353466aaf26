// OpenImageIO, loaded on first use: it reads the formats codecs.h does not (TIFF, TGA, BMP, ...)
// computes the comparison statistics of `pbrender compare` and the filtered resize of supersampling. It lives in a separate module,
// pbrender-oiio.so, that is dlopen'ed only then, because linking OpenImageIO into the executable
// makes every start — even `pbrender --version` — load ~260 shared libraries (~200 ms).
#pragma once

#include <string>

#include "image/codecs.h"

namespace pbr::oiio {

inline constexpr int kPluginAbi = 2;  // bump when Plugin changes

// ImageBufAlgo::compare's statistics over channels [0, channelEnd).
struct CompareStats {
    double meanError = 0, rmsError = 0, maxError = 0;
    int maxX = 0, maxY = 0, maxChannel = 0;
};

// What the module exports (pbrender_oiio_plugin()). Both sides are built from the same tree with
// the same compiler and standard library; the ABI number guards against a stale module.
struct Plugin {
    int abi;
    // false with `error` set when the file cannot be read.
    bool (*read)(const char* path, bool headerOnly, codec::Decoded& out, std::string& error);
    // a and b: width * height * channels floats.
    bool (*compare)(const float* a, const float* b, int width, int height, int channels, int channelEnd,
                    CompareStats& out, std::string& error);
    // ImageBufAlgo::resize of RGBA floats with the named filter (full width in output pixels).
    bool (*resize)(const float* src, int srcWidth, int srcHeight, float* dst, int dstWidth, int dstHeight,
                   const char* filter, float filterWidth, std::string& error);
    const char* (*version)();  // OpenImageIO's version string
};

// Loads the module on first use, from $PBRENDER_OIIO_PLUGIN, else beside the executable, else
// <executable>/../lib/pbrender/, else the build folder it was built in. Throws RenderError naming
// the places it looked when it cannot be loaded.
const Plugin& plugin();

// Whether the module has been loaded (by an earlier plugin() call) in this process.
bool loaded();

}  // namespace pbr::oiio
