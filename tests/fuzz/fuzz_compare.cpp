// Fuzz target: `compare`'s inputs — the tolerance file and the comparison of two images.
// Input: TOLERANCE_JSON '\0' MODE PAYLOAD. An invalid tolerance is reported and the default one is
// used, so the images are still compared. MODE bit 0 picks the payload:
//   0: two images built from the bytes: width, height, flags (bit 0 HDR, bit 1 candidate one pixel
//      wider, bit 2 a mask from the bytes), then raw float32 pixels (NaN and Inf included);
//   1: two image files (PNG/JPEG/EXR/HDR): a 2-byte little-endian length of the reference, the
//      reference, the candidate. MODE bit 1: ignore pixels whose reference alpha is 0.
#include <algorithm>
#include <cstring>
#include <string_view>

#include "compare/compare.h"
#include "compare/diff_map.h"
#include "compare/tolerance.h"
#include "fuzz_support.h"
#include "image/codecs.h"
#include "image/image_io.h"

namespace {

using namespace pbr;

constexpr long long kMaxFuzzPixels = 1 << 16;  // the decoders are fuzz_image's job; keep runs fast

// Reads the payload front to back; past its end every read is 0.
struct Bytes {
    std::string_view data;
    size_t at = 0;
    uint8_t byte() { return at < data.size() ? uint8_t(data[at++]) : 0; }
    float real() {
        uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits |= uint32_t(byte()) << (8 * i);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
};

Image imageFrom(Bytes& in, int w, int h) {
    Image image(w, h, 4);
    for (float& v : image.pixels) v = in.real();
    return image;
}

compare::CompareInputs synthesizedInputs(Bytes in) {
    const int w = 1 + in.byte() % 16, h = 1 + in.byte() % 16;
    const uint8_t flags = in.byte();
    Image reference = imageFrom(in, w, h);
    Image candidate = imageFrom(in, w + (flags & 2 ? 1 : 0), h);
    std::vector<uint8_t> mask;
    if (flags & 4)
        for (size_t i = 0; i < reference.pixelCount(); ++i) mask.push_back(in.byte() & 1);
    return compare::makeCompareInputs(std::move(reference), std::move(candidate), flags & 1,
                                      std::move(mask));
}

// nullopt when a file is not one of pbrender's own formats or claims too many pixels.
std::optional<compare::CompareInputs> fileInputs(std::string_view payload, bool referenceAlpha) {
    if (payload.size() < 2) return std::nullopt;
    const size_t split = std::min<size_t>(
        size_t(uint8_t(payload[0])) | size_t(uint8_t(payload[1])) << 8, payload.size() - 2);
    const auto bytes = reinterpret_cast<const uint8_t*>(payload.data()) + 2;
    fuzz::clearPrivateDir();
    const auto reference = fuzz::writeFile("reference", bytes, split);
    const auto candidate = fuzz::writeFile("candidate", bytes + split, payload.size() - 2 - split);
    for (const auto& p : {reference, candidate}) {
        if (codec::sniffFormat(p) == codec::Format::Other) return std::nullopt;
        const ImageFileInfo info = imageFileInfo(p);
        if (static_cast<long long>(info.width) * info.height > kMaxFuzzPixels) return std::nullopt;
    }
    return compare::loadCompareInputs(reference, candidate, {.referenceAlpha = referenceAlpha});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const size_t textEnd = std::min(input.find('\0'), input.size());
    compare::ToleranceSpec tolerance;
    fuzz::expectOnlyInputErrors([&] {
        tolerance = compare::parseToleranceSpec(input.substr(0, textEnd), "tolerance.json");
    });
    if (textEnd + 1 >= size) return 0;
    const uint8_t mode = data[textEnd + 1];
    const std::string_view payload = input.substr(textEnd + 2);
    fuzz::expectOnlyInputErrors([&] {
        std::optional<compare::CompareInputs> inputs;
        if (mode & 1)
            inputs = fileInputs(payload, mode & 2);
        else
            inputs = synthesizedInputs(Bytes{payload});
        if (!inputs) return;
        const compare::CompareResult result =
            compare::compareImages(*inputs, tolerance.fail, tolerance.warn);
        (void)result.status();
        (void)result.verdict.reasons();
        compare::heatMap(result.flip, inputs->mask);
        compare::absDifferenceImage(*inputs, compare::autoDifferenceScale(result.pixels));
        compare::displayImage(inputs->candidate, inputs->hdr);
    });
    return 0;
}
