#include "cli/outputs.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parallel_for.h"

namespace pbr::cli {

void checkOutputs(const std::vector<std::filesystem::path>& outputs) {
    if (outputs.empty())
        throw InputError("no output file: give -o FILE.png and/or -o FILE.exr, or list files in the scene's \"output\"");
    for (const auto& path : outputs) {
        if (!outputKindFor(path))
            throw InputError(path.string(), "unknown output extension '" + path.extension().string() +
                                                "': expected .png (tone-mapped sRGB) or .exr (linear radiance)");
        checkWritable(path);
    }
}

void writeOutputs(const std::vector<std::filesystem::path>& outputs, const Image& linear, const Image* withAovs,
                  const OutputSettings& settings) {
    // Each file is encoded on its own core (PNG's zlib and EXR's ZIP take about as long).
    parallelFor(outputs.size(), [&](size_t i) {
        const std::filesystem::path& path = outputs[i];
        switch (*outputKindFor(path)) {
            case OutputKind::Exr:
                writeExr(path, withAovs ? *withAovs : linear, settings.metadata, settings.exr);
                break;
            case OutputKind::Png: writePng(path, linear, settings.metadata, settings.display); break;
        }
    });
}

}  // namespace pbr::cli
