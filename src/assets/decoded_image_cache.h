// A disk cache of decoded glTF images: the RGBA8 texels that decoding a JPEG or PNG gives, keyed
// by the SHA-1 of its encoded bytes, in pbrender's cache folder beside the IBL entries. CI runs
// render the same assets again and again; reading 16 MB of texels back costs less than decoding
// a 2048² JPEG, and the decoder's working memory is never needed (docs/gltf-support.md, "Decoded
// image cache"). The same rules as the IBL cache: a folder or entry others could have written is
// not used, a bad entry is a warning, is removed and is a miss, and storing never fails a load.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "assets/model.h"

namespace pbr {

// Images whose texels are smaller than this are decoded every time: a file per tiny image costs
// more than decoding it.
inline constexpr std::size_t kMinCachedImageBytes = 256 * 1024;

class DecodedImageCache {
  public:
    explicit DecodedImageCache(std::filesystem::path dir);

    // 40 hex digits: SHA-1 of a versioned prefix and the encoded bytes.
    static std::string keyOf(std::span<const uint8_t> encoded);
    // dir/<key>.pbrimg
    std::filesystem::path entryPath(const std::string& key) const;

    // An image is stored the second time it is decoded, not the first: a first render (an empty
    // cache, a one-off model) then costs no more than without the cache, and the folder holds
    // only images that come back. The first decode leaves a marker: an entry without texels.
    enum class State { Miss, Seen, Hit };
    struct Lookup {
        State state = State::Miss;
        ImageData image;  // a Hit's width, height and rgba (name left empty)
    };
    Lookup lookup(const std::string& key) const;
    // Writes the entry (texels, or with `image` empty the marker) atomically; a failure is one
    // warning.
    void store(const std::string& key, const ImageData& image) const;
    void markSeen(const std::string& key) const { store(key, ImageData{}); }

  private:
    std::filesystem::path dir_;
};

}  // namespace pbr
