#include "environment/content_hash.h"

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "core/sha1.h"

namespace pbr {
namespace {

void appendU64(Sha1& sha, std::uint64_t v) {
    unsigned char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(v >> (8 * i));
    sha.append(bytes, sizeof bytes);
}

// The file's length (8 bytes, little-endian), then its bytes, so that concatenated files cannot
// be confused with differently split ones.
void appendFile(Sha1& sha, const std::filesystem::path& file) {
    std::error_code ec;
    const auto length = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(file.string(), "cannot read environment file: " + ec.message());
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(file.string(),
                         std::string("cannot read environment file: ") + std::strerror(errno));
    appendU64(sha, length);
    std::vector<char> chunk(1 << 20);
    std::uintmax_t total = 0;
    while (in) {
        in.read(chunk.data(), std::streamsize(chunk.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        sha.append(chunk.data(), got);
        total += got;
    }
    if (in.bad() || total != length)
        throw InputError(file.string(), "cannot read environment file (read " +
                                            std::to_string(total) + " of " +
                                            std::to_string(length) + " bytes)");
}

}  // namespace

std::string environmentContentHash(const EnvironmentDesc& env) {
    Sha1 sha;
    switch (env.kind) {
        case EnvironmentKind::Studio:
        case EnvironmentKind::Sky:
            sha.append(env.kind == EnvironmentKind::Studio ? "studio\n" : "sky\n");
            appendU64(sha, kProceduralEnvironmentVersion);
            break;
        case EnvironmentKind::Uniform:
            sha.append("uniform\n");
            for (int c = 0; c < 3; ++c) appendU64(sha, std::bit_cast<std::uint32_t>(env.color[c]));
            break;
        case EnvironmentKind::Panorama:
            sha.append("panorama\n");
            appendFile(sha, env.file);
            break;
        case EnvironmentKind::CubeFaces:
            if (env.faces.size() != 6)
                throw InputError("environment.faces",
                                 "expected 6 face files, got " + std::to_string(env.faces.size()));
            sha.append("cube-faces\n");
            for (const auto& face : env.faces) appendFile(sha, face);
            break;
    }
    return sha.hexDigest();
}

}  // namespace pbr
