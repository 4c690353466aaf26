// SHA-1 (nettle) for cache keys: the IBL cache's and the decoded-image cache's.
#pragma once

#include <nettle/sha1.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace pbr {

class Sha1 {
  public:
    Sha1() { sha1_init(&ctx_); }
    void append(const void* data, std::size_t n) { sha1_update(&ctx_, n, static_cast<const uint8_t*>(data)); }
    void append(std::string_view text) { append(text.data(), text.size()); }
    std::string hexDigest();  // 40 lowercase hex digits; ends the hash

  private:
    sha1_ctx ctx_;
};

// SHA-1 of `bytes` as 40 lowercase hex digits.
std::string sha1Hex(std::string_view bytes);

}  // namespace pbr
