#include "core/huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

namespace pbr {
namespace {

constexpr std::string_view kTunable = "glibc.malloc.hugetlb=1";

bool transparentHugePagesAvailable() {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    return std::getline(mode, line) && line.find("[never]") == std::string::npos;
}

bool allocatesLargeBuffers(int argc, char** argv) {
    if (argc < 2) return false;
    const std::string_view command = argv[1];
    return command == "render" || command == "compare";
}

}  // namespace

void reexecWithHugePages(int argc, char** argv) {
#ifdef __SANITIZE_ADDRESS__
    // AddressSanitizer replaces malloc, so glibc's tunable would have no effect: the re-exec would
    // only start the sanitizer runtime twice (CMakePresets.json "asan", tools/sanitize.sh).
    return;
#endif
    if (!allocatesLargeBuffers(argc, argv)) return;
    if (const char* opt = std::getenv("PBRENDER_HUGE_PAGES"); opt && std::string_view(opt) == "0") return;
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (current && std::string_view(current).find("glibc.malloc.hugetlb") != std::string_view::npos) return;
    if (!transparentHugePagesAvailable()) return;
    const std::string tunables = current && *current ? std::string(current) + ":" + std::string(kTunable)
                                                     : std::string(kTunable);
    if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    unsetenv("GLIBC_TUNABLES");  // exec failed: go on as we are
    if (current) setenv("GLIBC_TUNABLES", current, 1);
}

}  // namespace pbr
