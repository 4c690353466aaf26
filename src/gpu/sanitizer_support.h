// Support for the AddressSanitizer build (CMakePresets.json "asan", tools/sanitize.sh).
#pragma once

namespace pbr::gpu {

// LeakSanitizer reports leaks at process exit, after the Vulkan loader has unloaded the driver and
// layers in vkDestroyInstance: the frames of their leaks would read "<unknown module>" and could
// not be suppressed by library name (tools/lsan-suppressions.txt). Under AddressSanitizer this
// marks every library loaded so far RTLD_NODELETE; in other builds it does nothing.
void keepLoadedLibrariesForLeakReports();

}  // namespace pbr::gpu
