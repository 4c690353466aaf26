// pbrender's dlopen'ed modules (pbrender-oiio.so, pbrender-embree.so): libraries that are heavy
// to load or to start (OpenImageIO links ~260 libraries; Embree and TBB run static start-up code)
// live in modules that only the commands using them load, so that every other start stays fast.
#pragma once

#include <string>

namespace pbr {

struct PluginModule {
    const char* fileName;     // e.g. "pbrender-oiio.so"
    const char* pathVariable; // environment variable that names the module's path, tried first
    const char* entrySymbol;  // extern "C" function returning the module's table of functions
    const char* purpose;      // for the error: "this needs OpenImageIO"
};

// Loads the module from $pathVariable, else beside the executable, else
// <executable>/../lib/pbrender/, else the build folder it was built in, and returns what its entry
// function returns, once `accepts` (typically an ABI number check) says it is of this build. The
// module stays loaded for the life of the process. Throws RenderError naming the places tried.
const void* loadPluginModule(const PluginModule& module, bool (*accepts)(const void* table));

}  // namespace pbr
