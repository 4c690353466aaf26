// The renderer's version (CMake's project(VERSION)) and the build it came from.
#pragma once

#include <string>
#include <string_view>

namespace pbr {

std::string_view version();      // e.g. "0.1.0"
std::string_view buildCommit();  // "2d3bf21c4e5f", "…-dirty" for uncommitted changes, or "unknown"
std::string_view buildType();    // CMAKE_BUILD_TYPE: "Release", "Debug", ...

// "pbrender 0.1.0 (commit 2d3bf21c4e5f, Release build)": what --version prints.
std::string versionLine();

}  // namespace pbr
