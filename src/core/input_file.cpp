#include "core/input_file.h"

#include <fstream>

#include "core/byte_size.h"

namespace fs = std::filesystem;

namespace pbr {

std::string notRegularFileReason(const fs::path& path) {
    std::error_code ec;
    const fs::file_status s = fs::status(path, ec);
    if (ec && s.type() != fs::file_type::not_found)
        return "cannot be accessed (" + ec.message() + ")";
    switch (s.type()) {
        case fs::file_type::regular:
            return "";
        case fs::file_type::not_found:
            return "not found";
        case fs::file_type::directory:
            return "is a directory";
        case fs::file_type::fifo:
            return "is not a regular file (a FIFO)";
        case fs::file_type::character:
            return "is not a regular file (a character device)";
        case fs::file_type::block:
            return "is not a regular file (a block device)";
        case fs::file_type::socket:
            return "is not a regular file (a socket)";
        default:
            return "is not a regular file";
    }
}

void requireRegularFile(const fs::path& path, std::string_view what) {
    const std::string reason = notRegularFileReason(path);
    if (!reason.empty()) throw InputFileError(path, reason + "; expected " + std::string(what));
}

std::string readInputFile(const fs::path& path, std::uintmax_t maxBytes, std::string_view what) {
    requireRegularFile(path, what);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    const std::string limit =
        "; the ceiling for " + std::string(what) + " is " + formatBytes(maxBytes);
    if (!ec && size > maxBytes) throw InputFileError(path, "is " + formatBytes(size) + limit);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputFileError(path, "cannot be opened for reading");
    // Read at most one byte past the ceiling: the file may have grown since it was measured.
    std::string text(ec ? maxBytes + 1 : size + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    if (in.bad()) throw InputFileError(path, "read error");
    text.resize(std::size_t(in.gcount()));
    if (text.size() > maxBytes) throw InputFileError(path, "is larger than the ceiling" + limit);
    return text;
}

bool sameFile(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) {
        const bool same = fs::equivalent(a, b, ec);
        if (!ec) return same;
    }
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
    const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return ca == cb;
}

}  // namespace pbr
