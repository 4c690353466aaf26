#include "image/exr_header_check.h"

#include <cstdint>
#include <fstream>
#include <string>

#include "core/error.h"

namespace pbr::codec {

namespace {

constexpr uint32_t kMultiPartFlag = 0x1000;  // bit 12 of the version field (OpenEXR file layout)
constexpr size_t kMaxNameBytes = 256;        // names are at most 255 bytes with "long names"

bool readName(std::istream& in, std::string& name) {
    name.clear();
    for (char c; in.get(c);) {
        if (c == '\0') return true;
        if (name.size() >= kMaxNameBytes) return false;
        name += c;
    }
    return false;
}

bool readInt32(std::istream& in, int32_t& value) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
    value =
        int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
    return true;
}

}  // namespace

void checkExrAttributeSizes(const std::filesystem::path& path) {
    std::error_code ec;
    const auto fileBytes = std::filesystem::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    int32_t magic = 0, version = 0;
    if (ec || !readInt32(in, magic) || !readInt32(in, version)) return;
    const bool multiPart = uint32_t(version) & kMultiPartFlag;
    for (;;) {
        std::string name, type;
        bool first = true;
        while (readName(in, name) && !name.empty()) {
            first = false;
            int32_t size = 0;
            if (!readName(in, type) || !readInt32(in, size)) return;
            const auto left =
                fileBytes - std::min<std::uintmax_t>(fileBytes, std::uintmax_t(in.tellg()));
            if (size < 0 || std::uintmax_t(size) > left)
                throw InputError(path.string(),
                                 "cannot read EXR: header attribute '" + name + "' (" + type +
                                     ") claims " + std::to_string(size) +
                                     " bytes, but the file has " + std::to_string(left) +
                                     " left; the file is damaged");
            in.seekg(size, std::ios::cur);
        }
        // A single-part file has one header; a multi-part one ends with an empty header.
        if (!in || !multiPart || first) return;
    }
}

}  // namespace pbr::codec
