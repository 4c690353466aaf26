#include "gpu/sanitizer_support.h"

#ifdef __SANITIZE_ADDRESS__
#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>
#endif

namespace pbr::gpu {

void keepLoadedLibrariesForLeakReports() {
#ifdef __SANITIZE_ADDRESS__
    std::vector<std::string> loaded;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* names) {
            if (info->dlpi_name && *info->dlpi_name)
                static_cast<std::vector<std::string>*>(names)->emplace_back(info->dlpi_name);
            return 0;
        },
        &loaded);
    // Outside the iteration, which holds the loader's lock. RTLD_NOLOAD only flags loaded objects.
    for (const std::string& name : loaded)
        dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace pbr::gpu
