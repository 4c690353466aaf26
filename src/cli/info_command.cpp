// `pbrender info`: Vulkan devices, the one that would be used, library versions, and the paths
// pbrender reads from (asset root, search path) and writes to (the IBL cache); with --model, what a
// glTF file holds (cli/model_summary.h).
#include <cstdio>
#include <glm/detail/setup.hpp>
#include <nlohmann/json.hpp>

#include "assets/model_loader.h"
#include "cli/command.h"
#include "cli/model_summary.h"
#include "core/byte_size.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/version.h"
#include "environment/ibl_cache.h"
#include "gpu/device_info.h"
#include "scene/scene_paths.h"
#include "image/image_io.h"

namespace pbr::cli {

Command registerInfoCommand(CLI::App& parent) {
    auto* sub = parent.add_subcommand("info",
                                      "List Vulkan devices, the one pbrender would use, library "
                                      "versions, asset root, search path and cache");
    auto device = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    sub->add_option("--device", *device, "Show which device this INDEX or NAME-SUBSTRING selects");
    sub->add_flag("--json", *json, "Print the same information as JSON on stdout");
    auto model = std::make_shared<std::string>();
    sub->add_option("--model", *model,
                    "Instead: what this model file (glTF, OBJ, FBX, PLY, STL, DAE) holds as pbrender loads it (meshes, "
                    "materials and their KHR_materials layers, KHR_materials_variants, animations); no device is opened");
    return {sub, [device, json, model]() {
        if (!model->empty()) {
            const nlohmann::json summary = modelSummary(loadModel(*model));
            std::printf("%s", *json ? (dumpJson(summary, 2) + "\n").c_str() : modelSummaryText(summary).c_str());
            return int(kExitOk);
        }
        const std::vector<DeviceInfo> devices = listDevices();
        const uint32_t chosen = selectDevice(devices, *device);
        nlohmann::json doc;
        doc["version"] = std::string(version());
        doc["libraries"] = {{"vulkan-loader", vulkanLoaderVersion()},
                            {"vulkan-headers", vulkanHeaderVersion()},
                            {"openimageio", openImageIoVersion()},
                            {"libpng", imageCodecVersions().png},
                            {"libjpeg", imageCodecVersions().jpeg},
                            {"openexr", imageCodecVersions().exr},
                            {"glm", std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) +
                                        "." + std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION)},
                            {"nlohmann-json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                                  std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                                  std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
                            {"cli11", CLI11_VERSION}};
        for (const DeviceInfo& d : devices) {
            doc["devices"].push_back({{"index", d.index}, {"name", d.name}, {"type", d.type},
                                      {"driver", d.driverName}, {"driverInfo", d.driverInfo},
                                      {"apiVersion", d.apiVersion}, {"usable", d.usable},
                                      {"selected", d.index == chosen}, {"msaa", d.msaaSampleCounts},
                                      {"maxImageDimension2D", d.maxImageDimension2D}});
        }
        const IblCache cache(defaultCacheDir());
        const std::uintmax_t cacheBytes = cache.totalBytes();
        nlohmann::json searchPath = nlohmann::json::array();
        for (const auto& p : environmentSearchPath())
            searchPath.push_back(absoluteNormal(p).string());
        doc["paths"] = {
            {"assetRoot", assetRoot().string()},
            {"assetRootFrom", assetRootFromEnvironment() ? "PBRENDER_ASSET_ROOT" : "built in"},
            {"assetRootExists", std::filesystem::is_directory(assetRoot())},
            {"searchPath", searchPath},
            {"cacheDir", cache.dir().string()},
            {"cacheBytes", cacheBytes},
            {"cacheEntries", cache.entries().size()},
            {"cacheLimitBytes", IblCache::sizeLimit()}};
        if (*json) {
            std::printf("%s\n", dumpJson(doc, 2).c_str());
            return int(kExitOk);
        }
        std::printf("pbrender %s\n\nVulkan devices:\n", std::string(version()).c_str());
        for (const DeviceInfo& d : devices) {
            std::string msaa;
            for (int c : d.msaaSampleCounts) msaa += (msaa.empty() ? "" : "/") + std::to_string(c);
            std::printf("  %c %u: %s [%s] driver %s (%s), Vulkan %s, MSAA %s%s%s\n",
                         d.index == chosen ? '*' : ' ', d.index, d.name.c_str(), d.type.c_str(),
                         d.driverName.c_str(), d.driverInfo.c_str(), d.apiVersion.c_str(), msaa.c_str(),
                         d.usable ? "" : " — not usable: ", d.rejectReason.c_str());
        }
        std::printf("  (* = the device pbrender uses%s)\n\nLibraries:\n",
                     device->empty() ? " by default: a GPU if present, else lavapipe" : "");
        for (const auto& [name, value] : doc["libraries"].items())
            std::printf("  %-15s %s\n", name.c_str(), value.get<std::string>().c_str());
        std::printf("\nPaths:\n  asset root      %s (%s%s)\n", assetRoot().string().c_str(),
                    assetRootFromEnvironment() ? "from PBRENDER_ASSET_ROOT"
                                               : "built in; set PBRENDER_ASSET_ROOT to change it",
                    std::filesystem::is_directory(assetRoot()) ? "" : "; missing");
        std::string entries;
        for (const auto& p : searchPath)
            entries += (entries.empty() ? "" : ":") + p.get<std::string>();
        std::printf("  search path     %s\n",
                    entries.empty() ? "(PBRENDER_SEARCH_PATH unset)" : entries.c_str());
        std::printf("  IBL cache       %s, %s in %zu entries (see 'pbrender cache')\n",
                    cache.dir().string().c_str(), formatBytes(cacheBytes).c_str(),
                    cache.entries().size());
        return int(kExitOk);
    }};
}

}  // namespace pbr::cli
