#include "assets/assimp_file_access.h"

#include <algorithm>

#include "core/input_file.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

fs::path canonicalForPolicy(const char* file) {
    std::error_code ec;
    return fs::weakly_canonical(fs::absolute(file, ec), ec);
}

}  // namespace

bool assimpPathInsideFolder(const fs::path& path, const fs::path& folder) {
    const fs::path rel = path.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}

bool PolicyIoSystem::Exists(const char* file) const {
    const bool exists = DefaultIOSystem::Exists(file);
    if (!exists && canonicalForPolicy(file) != access_.model &&
        std::find(access_.missing.begin(), access_.missing.end(), std::string(file)) ==
            access_.missing.end())
        access_.missing.emplace_back(file);
    return exists;
}

Assimp::IOStream* PolicyIoSystem::Open(const char* file, const char* mode) {
    const fs::path canonical = canonicalForPolicy(file);
    auto refuse = [&](const std::string& why) -> Assimp::IOStream* {
        if (access_.violation.empty()) access_.violation = "'" + std::string(file) + "' " + why;
        return nullptr;
    };
    if (std::string(mode).find_first_of("wa+") != std::string::npos)
        return refuse("would be written");
    if (!access_.allowExternal && canonical != access_.model &&
        !assimpPathInsideFolder(canonical, access_.model.parent_path()))
        return refuse("resolves to " + canonical.string() + ", outside the model's folder " +
                      access_.model.parent_path().string() + " (--allow-external-paths reads it)");
    const std::string reason = notRegularFileReason(canonical);
    if (reason == "not found") {
        if (std::find(access_.missing.begin(), access_.missing.end(), std::string(file)) ==
            access_.missing.end())
            access_.missing.emplace_back(file);
        return nullptr;
    }
    if (!reason.empty()) return refuse(reason);
    std::error_code ec;
    if (fs::file_size(canonical, ec) > kMaxModelFileBytes)
        return refuse("is larger than the model file limit of 2 GiB");
    if (std::find(access_.filesRead.begin(), access_.filesRead.end(), canonical) ==
        access_.filesRead.end())
        access_.filesRead.push_back(canonical);
    return DefaultIOSystem::Open(file, mode);
}

}  // namespace pbr
