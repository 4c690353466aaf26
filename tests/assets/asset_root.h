// Where the shared third-party test models live: $PBRENDER_ASSET_ROOT, else the build's default.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace pbr::test {

// Empty when neither names an existing directory with a models/ folder.
inline std::filesystem::path assetRoot() {
    std::filesystem::path root;
    if (const char* env = std::getenv("PBRENDER_ASSET_ROOT"); env && *env) root = env;
#ifdef PBR_TEST_ASSET_ROOT
    else root = PBR_TEST_ASSET_ROOT;
#endif
    std::error_code ec;
    return std::filesystem::is_directory(root / "models", ec) ? root : std::filesystem::path();
}

}  // namespace pbr::test

// In a GoogleTest body: skip, saying why, when the shared assets are absent.
#define REQUIRE_ASSETS()                                                                              \
    if (::pbr::test::assetRoot().empty())                                                             \
    GTEST_SKIP() << "shared test assets not found: set PBRENDER_ASSET_ROOT (or configure with "       \
                    "-DPBRENDER_ASSET_ROOT) to the folder holding models/"
