// The file-access policy of gltf_file_access.h for files Assimp opens itself (an OBJ's .mtl, a
// DAE's or FBX's external parts): inside the model's folder tree unless external paths are
// allowed, regular files only, each at most kMaxModelFileBytes. Every file opened is recorded so
// outputs can be kept from overwriting it. Internal to assets/.
#pragma once

#include <assimp/DefaultIOSystem.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pbr {

struct AssimpFileAccess {
    std::filesystem::path model;  // the model file, canonical
    bool allowExternal = false;
    std::vector<std::filesystem::path> filesRead;  // each once, in order of first opening
    std::vector<std::string> missing;              // files Assimp looked for and did not find
    std::string violation;                         // the first refused open, for the error message
};

// True when `path` lies inside `folder` (both lexically normal).
bool assimpPathInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder);

// Assimp's default file system behind the policy of `access` (which it fills in).
class PolicyIoSystem : public Assimp::DefaultIOSystem {
  public:
    explicit PolicyIoSystem(AssimpFileAccess& access) : access_(access) {}
    bool Exists(const char* file) const override;
    Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;

  private:
    AssimpFileAccess& access_;
};

}  // namespace pbr
