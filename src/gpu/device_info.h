// What `pbrender info` and device selection know about a Vulkan physical device. No Vulkan
// headers here, so the CLI can print it without compiling Vulkan-Hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pbr {

struct DeviceInfo {
    uint32_t index = 0;
    std::string name;        // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string type;        // "discrete-gpu", "integrated-gpu", "virtual-gpu", "cpu", "other"
    std::string driverName;  // e.g. "llvmpipe"
    std::string driverInfo;  // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    std::string apiVersion;  // e.g. "1.3.230"
    uint32_t maxImageDimension2D = 0;
    std::vector<int> msaaSampleCounts;  // colour+depth framebuffer sample counts supported
    uint64_t memoryHeapBytes = 0;       // the largest device-local heap (lavapipe: its one heap)
    uint64_t maxAllocationBytes = 0;    // maxMemoryAllocationSize: the largest single allocation
    bool usable = true;                 // has a graphics+compute queue and Vulkan 1.2
    std::string rejectReason;           // why not usable
};

struct GpuOptions {
    std::string deviceSelector;  // "" = automatic; digits = index; otherwise a name substring
    bool validate = false;       // VK_LAYER_KHRONOS_validation; every message becomes an error
};

// Lists the physical devices (creates and destroys an instance). Throws RenderError with
// installation advice when no Vulkan driver is present.
std::vector<DeviceInfo> listDevices();

// Versions of the Vulkan loader found at run time and of the headers built against.
std::string vulkanLoaderVersion();
std::string vulkanHeaderVersion();

// The index listDevices() order would pick for `selector`; throws InputError if nothing matches.
uint32_t selectDevice(const std::vector<DeviceInfo>& devices, const std::string& selector);

}  // namespace pbr
