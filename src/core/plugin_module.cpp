#include "core/plugin_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

std::vector<fs::path> moduleCandidates(const PluginModule& module) {
    std::vector<fs::path> paths;
    if (const char* env = std::getenv(module.pathVariable); env && *env) paths.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back(exe.parent_path() / module.fileName);
        paths.push_back(exe.parent_path().parent_path() / "lib" / "pbrender" / module.fileName);
    }
    paths.push_back(fs::path(PBRENDER_PLUGIN_BUILD_DIR) / module.fileName);
    return paths;
}

}  // namespace

const void* loadPluginModule(const PluginModule& module, bool (*accepts)(const void* table)) {
    std::string tried;
    for (const fs::path& path : moduleCandidates(module)) {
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
        using Entry = const void* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, module.entrySymbol));
        const void* table = entry ? entry() : nullptr;
        if (table && accepts(table)) return table;
        tried += "\n  " + path.string() + ": not a pbrender module of this version";
        dlclose(handle);
    }
    throw RenderError(std::string(module.purpose) + " through pbrender's module " + module.fileName +
                      ", which could not be loaded (set " + module.pathVariable + " to its path):" + tried);
}

}  // namespace pbr
