// Which files a glTF may make pbrender read: the file-access policy (docs/gltf-support.md).
// Buffer and image URIs must stay inside the model's folder tree — no "../" out of it, no
// absolute paths, no file:// or other schemes, no symbolic link leading out — unless external
// paths are allowed (--allow-external-paths). Only regular files are read, each at most
// kMaxModelFileBytes. Every file read is recorded, so outputs can be kept from overwriting it.
#pragma once

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pbr::gltf {

struct FileAccess {
    std::filesystem::path root;  // the model's folder, canonical
    bool allowExternal = false;
    std::vector<std::filesystem::path> filesRead;
    std::string violation;  // the first refused read, for the error message
};

// Filesystem callbacks for tinygltf that enforce `access` (and record into it).
tinygltf::FsCallbacks fileCallbacks(FileAccess& access);

// Checks every buffers[i].uri and images[i].uri of the glTF JSON `doc` against the policy before
// anything is read; throws InputError naming the file and the element ("buffers[0].uri").
void checkUris(const std::string& file, const std::string& documentJson, const FileAccess& access);

}  // namespace pbr::gltf
