// A guard in front of OpenEXR: its header reader allocates (and for string attributes clears)
// the size an attribute claims before reading it, so a 250-byte file claiming a 1.8 GB string
// took 1.8 GB of memory (found by tests/fuzz/fuzz_image).
#pragma once

#include <filesystem>

namespace pbr::codec {

// Walks the header(s) of the EXR file `path` (every part of a multi-part file) and throws
// InputError naming the file and the attribute when an attribute claims more bytes than the file
// has left, or a negative size. Anything else (a bad magic number, a truncated name) is left to
// OpenEXR, which reports it.
void checkExrAttributeSizes(const std::filesystem::path& path);

}  // namespace pbr::codec
