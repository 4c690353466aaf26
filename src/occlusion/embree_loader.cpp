#include <mutex>

#include "core/plugin_module.h"
#include "occlusion/embree_plugin.h"

namespace pbr::embree {
namespace {

bool isThisEmbreeAbi(const void* table) { return static_cast<const Plugin*>(table)->abi == kPluginAbi; }

}  // namespace

const Plugin& plugin() {
    static std::once_flag once;
    static const Plugin* loaded = nullptr;
    std::call_once(once, [] {
        const PluginModule module{.fileName = "pbrender-embree.so",
                                  .pathVariable = "PBRENDER_EMBREE_PLUGIN",
                                  .entrySymbol = "pbrender_embree_plugin",
                                  .purpose = "ambient occlusion needs Embree"};
        loaded = static_cast<const Plugin*>(loadPluginModule(module, isThisEmbreeAbi));
    });
    return *loaded;
}

}  // namespace pbr::embree
