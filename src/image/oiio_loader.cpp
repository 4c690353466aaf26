#include <atomic>
#include <mutex>

#include "core/plugin_module.h"
#include "image/oiio_plugin.h"

namespace pbr::oiio {
namespace {

std::atomic<const Plugin*> loadedPlugin{nullptr};

bool isThisOiioAbi(const void* table) { return static_cast<const Plugin*>(table)->abi == kPluginAbi; }

}  // namespace

const Plugin& plugin() {
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    if (!loadedPlugin) {
        const PluginModule module{.fileName = "pbrender-oiio.so",
                                  .pathVariable = "PBRENDER_OIIO_PLUGIN",
                                  .entrySymbol = "pbrender_oiio_plugin",
                                  .purpose = "this needs OpenImageIO"};
        loadedPlugin = static_cast<const Plugin*>(loadPluginModule(module, isThisOiioAbi));
    }
    return *loadedPlugin;
}

bool loaded() { return loadedPlugin != nullptr; }

}  // namespace pbr::oiio
