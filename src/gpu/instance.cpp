#include "gpu/instance.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "gpu/format_requirements.h"
#include "gpu/sanitizer_support.h"

namespace pbr::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDriverAdvice =
    "no Vulkan driver found. Install one: 'apt-get install mesa-vulkan-drivers' provides Mesa "
    "lavapipe (CPU), or install your GPU vendor's Vulkan driver";

}  // namespace

std::string versionString(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

namespace {

std::string typeName(vk::PhysicalDeviceType type) {
    switch (type) {
        case vk::PhysicalDeviceType::eDiscreteGpu: return "discrete-gpu";
        case vk::PhysicalDeviceType::eIntegratedGpu: return "integrated-gpu";
        case vk::PhysicalDeviceType::eVirtualGpu: return "virtual-gpu";
        case vk::PhysicalDeviceType::eCpu: return "cpu";
        default: return "other";
    }
}

}  // namespace

vk::raii::Instance createInstance(const vk::raii::Context& context, bool validate,
                                  const vk::DebugUtilsMessengerCreateInfoEXT* messenger) {
    std::vector<const char*> layers, extensions;
    if (validate) {
        const auto available = context.enumerateInstanceLayerProperties();
        const bool found = std::any_of(available.begin(), available.end(), [](const auto& l) {
            return std::string_view(l.layerName.data()) == kValidationLayer;
        });
        if (!found)
            throw RenderError(std::string("--validate needs ") + kValidationLayer +
                              ": install it with 'apt-get install vulkan-validationlayers'");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    }
    // Synchronization validation too: missing or wrong barriers (read-after-write hazards between
    // passes, copies and the host) are reported like any other validation message.
    const vk::ValidationFeatureEnableEXT syncValidation = vk::ValidationFeatureEnableEXT::eSynchronizationValidation;
    const vk::ValidationFeaturesEXT features{.pNext = messenger,
                                             .enabledValidationFeatureCount = 1,
                                             .pEnabledValidationFeatures = &syncValidation};
    const vk::ApplicationInfo app{.pApplicationName = "pbrender",
                                  .applicationVersion = 1,
                                  .pEngineName = "pbrender",
                                  .apiVersion = VK_API_VERSION_1_3};
    const vk::InstanceCreateInfo info{.pNext = validate ? static_cast<const void*>(&features) : messenger,
                                      .pApplicationInfo = &app,
                                      .enabledLayerCount = uint32_t(layers.size()),
                                      .ppEnabledLayerNames = layers.data(),
                                      .enabledExtensionCount = uint32_t(extensions.size()),
                                      .ppEnabledExtensionNames = extensions.data()};
    try {
        return vk::raii::Instance(context, info);
    } catch (const vk::IncompatibleDriverError&) {
        throw RenderError(kNoDriverAdvice);
    } catch (const vk::InitializationFailedError&) {
        throw RenderError(kNoDriverAdvice);
    }
}

std::vector<vk::raii::PhysicalDevice> physicalDevices(const vk::raii::Instance& instance) {
    std::vector<vk::raii::PhysicalDevice> devices;
    try {
        devices = vk::raii::PhysicalDevices(instance);
    } catch (const vk::SystemError&) {
    }
    if (devices.empty()) throw RenderError(kNoDriverAdvice);
    keepLoadedLibrariesForLeakReports();  // the driver and layers are loaded by now
    return devices;
}

int findQueueFamily(const vk::raii::PhysicalDevice& device) {
    const auto families = device.getQueueFamilyProperties();
    const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
    for (size_t i = 0; i < families.size(); ++i)
        if ((families[i].queueFlags & wanted) == wanted) return int(i);
    return -1;
}

DeviceInfo describe(const vk::raii::PhysicalDevice& device, uint32_t index) {
    const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceVulkan11Properties,
                                             vk::PhysicalDeviceVulkan12Properties>();
    const auto& props = chain.get<vk::PhysicalDeviceProperties2>().properties;
    const auto& props12 = chain.get<vk::PhysicalDeviceVulkan12Properties>();
    DeviceInfo info;
    info.index = index;
    info.name = props.deviceName.data();
    info.type = typeName(props.deviceType);
    info.driverName = props12.driverName.data();
    info.driverInfo = props12.driverInfo.data();
    info.apiVersion = versionString(props.apiVersion);
    info.maxImageDimension2D = props.limits.maxImageDimension2D;
    info.maxAllocationBytes = chain.get<vk::PhysicalDeviceVulkan11Properties>().maxMemoryAllocationSize;
    const vk::PhysicalDeviceMemoryProperties memory = device.getMemoryProperties();
    for (uint32_t h = 0; h < memory.memoryHeapCount; ++h)
        if (memory.memoryHeaps[h].flags & vk::MemoryHeapFlagBits::eDeviceLocal)
            info.memoryHeapBytes = std::max<uint64_t>(info.memoryHeapBytes, memory.memoryHeaps[h].size);
    const vk::SampleCountFlags counts =
        props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
    for (int n : {1, 2, 4, 8, 16})
        if (counts & vk::SampleCountFlagBits(n)) info.msaaSampleCounts.push_back(n);
    if (props.apiVersion < VK_API_VERSION_1_3) {
        info.usable = false;
        info.rejectReason = "needs Vulkan 1.3 (dynamic rendering, synchronization2)";
    } else if (findQueueFamily(device) < 0) {
        info.usable = false;
        info.rejectReason = "no queue family with graphics and compute";
    } else if (const auto missing = missingFormatFeatures([&](vk::Format f) {
                   return device.getFormatProperties(f).optimalTilingFeatures;
               });
               !missing.empty()) {
        info.usable = false;
        info.rejectReason = "missing format features: " + missing.front() +
                            (missing.size() > 1 ? " (and " + std::to_string(missing.size() - 1) + " more)" : "");
    }
    return info;
}

}  // namespace pbr::gpu

namespace pbr {

std::vector<DeviceInfo> listDevices() {
    vk::raii::Context context;
    vk::raii::Instance instance = gpu::createInstance(context, false, nullptr);
    std::vector<DeviceInfo> infos;
    const auto devices = gpu::physicalDevices(instance);
    for (size_t i = 0; i < devices.size(); ++i) infos.push_back(gpu::describe(devices[i], uint32_t(i)));
    return infos;
}

std::string vulkanLoaderVersion() {
    uint32_t v = 0;
    if (vkEnumerateInstanceVersion(&v) != VK_SUCCESS) return "unknown";
    return gpu::versionString(v);
}

std::string vulkanHeaderVersion() { return gpu::versionString(VK_HEADER_VERSION_COMPLETE); }

uint32_t selectDevice(const std::vector<DeviceInfo>& devices, const std::string& selector) {
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    };
    std::string names;
    for (const DeviceInfo& d : devices) names += "\n  " + std::to_string(d.index) + ": " + d.name;
    if (selector.empty()) {
        // Prefer real GPUs, then anything usable (lavapipe is a CPU device).
        for (const char* type : {"discrete-gpu", "integrated-gpu", "virtual-gpu", "cpu", "other"})
            for (const DeviceInfo& d : devices)
                if (d.usable && d.type == type) return d.index;
        throw RenderError("no usable Vulkan device:" + names);
    }
    const bool isIndex = std::all_of(selector.begin(), selector.end(), ::isdigit);
    for (const DeviceInfo& d : devices) {
        const bool match = isIndex ? std::to_string(d.index) == selector
                                   : lower(d.name).find(lower(selector)) != std::string::npos;
        if (!match) continue;
        if (!d.usable) throw InputError("--device " + selector, d.name + " is not usable: " + d.rejectReason);
        return d.index;
    }
    throw InputError("--device " + selector, "no Vulkan device matches; devices found:" + names);
}

}  // namespace pbr
