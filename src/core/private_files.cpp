#include "core/private_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"

namespace pbr {
namespace {

std::optional<std::string> ownershipProblem(const struct stat& st) {
    if (st.st_uid != ::geteuid())
        return "owned by user " + std::to_string(st.st_uid) + ", not by this user (" +
               std::to_string(::geteuid()) + ")";
    if (st.st_mode & (S_IWGRP | S_IWOTH)) return std::string("writable by other users");
    return std::nullopt;
}

}  // namespace

std::optional<std::string> privateFolderProblem(const std::filesystem::path& folder) {
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) return std::string(std::strerror(errno));
    if (!S_ISDIR(st.st_mode)) return std::string("not a folder");
    return ownershipProblem(st);
}

std::optional<std::string> privateFileProblem(const std::filesystem::path& file) {
    struct stat st {};
    if (::lstat(file.c_str(), &st) != 0) return std::string(std::strerror(errno));
    if (S_ISLNK(st.st_mode)) return std::string("a symbolic link");
    if (!S_ISREG(st.st_mode)) return std::string("not a regular file");
    return ownershipProblem(st);
}

bool createPrivateFolder(const std::filesystem::path& folder, std::string& error) {
    std::error_code ec;
    if (std::filesystem::is_directory(folder, ec)) return true;
    if (folder.has_parent_path()) std::filesystem::create_directories(folder.parent_path(), ec);
    if (ec) {
        error = ec.message();
        return false;
    }
    if (::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST) {
        error = std::strerror(errno);
        return false;
    }
    return true;
}

void writePrivateFile(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_symlink(file, ec)) fs::remove(file, ec);
    writeAtomically(file, [&](const fs::path& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(std::strerror(errno));
        // Owner-only whatever the umask (002 would make it group-writable, and loads refuse
        // files others may write).
        fs::permissions(temp, fs::perms::owner_read | fs::perms::owner_write);
        write(out);
        out.close();
        if (!out) throw std::runtime_error("write failed (disk full?)");
    });
}

}  // namespace pbr
