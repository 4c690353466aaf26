#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "image/oiio_plugin.h"

namespace fs = std::filesystem;

namespace pbr::oiio {
namespace {

constexpr const char* kModuleName = "pbrender-oiio.so";
std::atomic<const Plugin*> loadedPlugin{nullptr};

std::vector<fs::path> candidates() {
    std::vector<fs::path> paths;
    if (const char* env = std::getenv("PBRENDER_OIIO_PLUGIN"); env && *env) paths.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back(exe.parent_path() / kModuleName);
        paths.push_back(exe.parent_path().parent_path() / "lib" / "pbrender" / kModuleName);
    }
    paths.push_back(fs::path(PBRENDER_PLUGIN_BUILD_DIR) / kModuleName);
    return paths;
}

const Plugin* load() {
    std::string tried;
    for (const fs::path& path : candidates()) {
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) {
            tried += "\n  " + path.string() + ": not found";
            continue;
        }
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += "\n  " + path.string() + ": " + dlerror();
            continue;
        }
        using Entry = const Plugin* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "pbrender_oiio_plugin"));
        const Plugin* p = entry ? entry() : nullptr;
        if (p && p->abi == kPluginAbi) return p;  // stays loaded for the life of the process
        tried += "\n  " + path.string() + ": not a pbrender OpenImageIO module of this version";
        dlclose(handle);
    }
    throw RenderError("this needs OpenImageIO through pbrender's module " + std::string(kModuleName) +
                      ", which could not be loaded (set PBRENDER_OIIO_PLUGIN to its path):" + tried);
}

}  // namespace

const Plugin& plugin() {
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    if (!loadedPlugin) loadedPlugin = load();
    return *loadedPlugin;
}

bool loaded() { return loadedPlugin != nullptr; }

}  // namespace pbr::oiio
