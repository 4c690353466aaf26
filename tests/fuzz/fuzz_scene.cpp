// Fuzz target: the scene parser and validator (`pbrender validate`) with --set overrides.
// Input: the scene JSON text, optionally followed by NUL-separated --set assignments
// ("SCENE\0camera.fov=30\0models[0].scale=2"); scene.dict supplies keys and values to compose
// them from. A scene that validates must also survive its own dump (sceneToJson → parseScene),
// which `--dump-scene` promises.
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.h"
#include "scene/scene_json.h"

namespace {

constexpr size_t kMaxSets = 8;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace pbr;
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const size_t sceneEnd = std::min(input.find('\0'), input.size());
    SceneLoadOptions options;
    for (size_t start = sceneEnd; start < input.size() && options.sets.size() < kMaxSets;) {
        const size_t end = std::min(input.find('\0', start + 1), input.size());
        options.sets.emplace_back(input.substr(start + 1, end - start - 1));
        start = end;
    }
    const auto file = fuzz::writeInput("scene.json", data, sceneEnd);
    fuzz::expectOnlyInputErrors([&] {
        const Scene scene = loadSceneFile(file, options);
        try {
            parseScene(sceneToJson(scene), file, {});
        } catch (const InputError& e) {
            throw std::logic_error(std::string("the dump of a valid scene does not parse: ") +
                                   e.what());
        }
    });
    return 0;
}
