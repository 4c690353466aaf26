// Reading input files safely: only regular files are opened (a folder, FIFO or device is named as
// such, so a read can neither block nor run without end), and at most a documented size is read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace pbr {

// What the functions below throw: the file and the problem, also separately.
class InputFileError : public InputError {
  public:
    InputFileError(const std::filesystem::path& file, std::string problem)
        : InputError(file.string(), problem), problem_(std::move(problem)) {}
    const std::string& problem() const { return problem_; }

  private:
    std::string problem_;
};

// Ceilings on what is read into memory whole (docs/scene-format.md, "Limits").
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64ull << 20;     // scene JSON
inline constexpr std::uintmax_t kMaxToleranceFileBytes = 1ull << 20;  // compare --tolerance
inline constexpr std::uintmax_t kMaxModelFileBytes = 2ull << 30;      // .gltf, .glb, .bin, images

// Why `path` is not a readable regular file ("is a directory", "is not a regular file (a FIFO)",
// "not found"), or "" when it is one. Symbolic links are followed.
std::string notRegularFileReason(const std::filesystem::path& path);

// Throws InputFileError("PATH: is a directory; expected WHAT") unless `path` is a regular file.
void requireRegularFile(const std::filesystem::path& path, std::string_view what);

// The whole content of a regular file of at most `maxBytes` bytes. Throws InputError naming the
// file: not a regular file, larger than the ceiling, or unreadable.
std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                          std::string_view what);

// Whether two paths name the same file: filesystem identity when both exist (hard and symbolic
// links included), else the same weakly canonical path (a file about to be created).
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace pbr
