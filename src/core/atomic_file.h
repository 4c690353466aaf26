// Writes a file so that readers see either the old content or the complete new one, never a
// partial file: write to a temporary name in the same folder, then rename over the target.
#pragma once

#include <filesystem>
#include <functional>

namespace pbr {

// Creates `target`'s missing folders (as Blender does), calls write(tempPath) and renames
// tempPath to `target` if it returns without throwing. On any exception the temporary file is
// removed and the exception propagates. A `target` that is a symbolic link is written through:
// the file it names is replaced, the link stays.
void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path& tempPath)>& write);

// Throws InputError unless `target` can be written: it is not a folder nor a read-only file
// (no write permission bit; checked by mode, so also for root), and its nearest existing
// ancestor is a writable folder (missing folders below it will be created), not a file ("'out' is
// a file, not a folder"). Used to reject bad output paths before any rendering starts.
void checkWritable(const std::filesystem::path& target);

// Creates the missing folders above `target`. Throws InputError naming the one it cannot create.
void createOutputFolder(const std::filesystem::path& target);

}  // namespace pbr
