// Fuzz target: the image decoders pbrender calls directly (PNG, JPEG, EXR, HDR — image/codecs.h)
// through image_io.h, then the environment paths an image takes: a panorama resampled to a cube
// map, and a six-face cube map (the image as all six faces). Other formats go to OpenImageIO's
// module, which is not pbrender's code, so they are skipped.
#include "environment/cube_faces.h"
#include "environment/cubemap.h"
#include "fuzz_support.h"
#include "image/codecs.h"
#include "image/image_io.h"
#include "scene/scene.h"

namespace {

// Decoding a header's claim up to kMaxImagePixels (16384²) is allowed but takes seconds to minutes
// under the sanitizers; 256² reaches every decoder path, so larger claims stop after the header.
constexpr long long kMaxFuzzPixels = 1 << 16;
constexpr int kFaceSize = 8;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pbr;
    const auto file = fuzz::writeInput("image", data, size);
    if (codec::sniffFormat(file) == codec::Format::Other) return 0;
    fuzz::expectOnlyInputErrors([&] {
        const ImageFileInfo info = imageFileInfo(file);
        if (static_cast<long long>(info.width) * info.height > kMaxFuzzPixels) return;
        const Image raw = readImageRaw(file);
        const Image image = readImage(file);
        EnvironmentDesc panorama;
        panorama.kind = EnvironmentKind::Panorama;
        panorama.file = file;
        buildEnvironmentCubemap(panorama, kFaceSize);
        Cubemap cube = makeCubemap(kFaceSize);
        loadCubeFaces(std::vector<std::filesystem::path>(6, file), cube);
    });
    return 0;
}
