// Checks for files only this user may have written: a cache shared with other users could be
// poisoned (a forged entry with a valid checksum), so cache folders and entries are used only
// when they are private.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <optional>
#include <string>

namespace pbr {

// Why `folder` is not private, or nullopt when it is: it exists, is a folder (a symbolic link to
// one is followed), is owned by the effective user and is not writable by its group or others.
std::optional<std::string> privateFolderProblem(const std::filesystem::path& folder);

// Why `file` is not private, or nullopt when it is: a regular file, not a symbolic link, owned by
// the effective user and not writable by its group or others. A missing file is a problem too
// ("does not exist"); callers test for existence first.
std::optional<std::string> privateFileProblem(const std::filesystem::path& file);

// Creates `folder` (and missing parents) with the new leaf readable and writable by its owner
// only (0700). An existing folder is left as it is. Returns false with `error` set on failure.
bool createPrivateFolder(const std::filesystem::path& folder, std::string& error);

// Writes `file` atomically (core/atomic_file.h) and readable and writable by its owner only,
// whatever the umask; a symbolic link in its place is replaced, never written through. `write`
// fills the stream. Throws std::runtime_error when the file cannot be written (disk full ...).
void writePrivateFile(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

}  // namespace pbr
