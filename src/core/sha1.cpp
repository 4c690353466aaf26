#include "core/sha1.h"

namespace pbr {

std::string Sha1::hexDigest() {
    uint8_t digest[SHA1_DIGEST_SIZE];
    sha1_digest(&ctx_, sizeof digest, digest);
    static const char* const kHex = "0123456789abcdef";
    std::string hex;
    for (uint8_t b : digest) hex += {kHex[b >> 4], kHex[b & 15]};
    return hex;
}

std::string sha1Hex(std::string_view bytes) {
    Sha1 sha;
    sha.append(bytes);
    return sha.hexDigest();
}

}  // namespace pbr
