#include "core/atomic_file.h"

#include <limits.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/interrupt.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

// A unique sibling name that keeps the extension, so extension-driven writers still work.
// The stem is shortened where needed, so that a target name near the file-name limit still has a
// temporary name within it.
fs::path temporarySibling(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    const std::string suffix = ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                               target.extension().string();
    std::string stem = target.stem().string();
    stem.resize(std::min(stem.size(), size_t(NAME_MAX) - 1 - suffix.size()));
    return target.parent_path() / ("." + stem + suffix);
}

// Library messages (libpng, OpenEXR) name the file they were given: the temporary one.
std::string withTargetName(std::string message, const fs::path& temp, const fs::path& target) {
    const std::string tempName = temp.filename().string(), targetName = target.filename().string();
    for (size_t at = message.find(tempName); at != std::string::npos;
         at = message.find(tempName, at + targetName.size()))
        message.replace(at, tempName.size(), targetName);
    return message;
}

fs::path folderOf(const fs::path& target) {
    return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// A symbolic link is written through: the file it names is replaced and the link stays a link
// (as a shell redirection would), instead of the link itself becoming a regular file.
fs::path resolvedTarget(const fs::path& target) {
    std::error_code ec;
    if (!fs::is_symlink(target, ec)) return target;
    const fs::path real = fs::weakly_canonical(target, ec);
    return ec ? target : real;
}

}  // namespace

void writeAtomically(const fs::path& requested, const std::function<void(const fs::path&)>& write) {
    const fs::path target = resolvedTarget(requested);
    createOutputFolder(target);
    const fs::path temp = temporarySibling(target);
    InterruptibleTemporary registered(temp);
    auto discard = [&] {
        std::error_code ignored;
        fs::remove(temp, ignored);
    };
    try {
        write(temp);
        try {
            registered.renameTo(target);
        } catch (const fs::filesystem_error& e) {
            throw InputError(target.string(), "cannot write output: " + e.code().message());
        }
    } catch (const InputError& e) {
        discard();
        throw InputError(withTargetName(e.what(), temp, target));
    } catch (const RenderError& e) {
        discard();
        throw RenderError(withTargetName(e.what(), temp, target));
    } catch (...) {
        discard();
        throw;
    }
}

void checkWritable(const fs::path& target) {
    if (const size_t length = target.filename().string().size(); length > NAME_MAX)
        throw InputError(target.string(), "output file name is " + std::to_string(length) +
                                              " bytes long; file systems allow at most " +
                                              std::to_string(NAME_MAX));
    std::error_code ec;
    if (fs::is_directory(target, ec))
        throw InputError(target.string(), "output path is a folder, expected a file name");
    // Mode bits, not access(2): root may write anything, but a file someone made read-only is
    // not to be replaced silently.
    const fs::file_status existingFile = fs::status(target, ec);
    if (!ec && fs::is_regular_file(existingFile) &&
        (existingFile.permissions() & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) ==
            fs::perms::none)
        throw InputError(target.string(), "output file is read-only: remove it or make it writable to replace it");
    // The nearest folder that exists: the missing ones below it are created when writing.
    fs::path existing = folderOf(target);
    while (!fs::exists(existing, ec) && existing.has_relative_path() &&
           existing != existing.parent_path())
        existing = existing.parent_path().empty() ? fs::path(".") : existing.parent_path();
    if (fs::exists(existing, ec) && !fs::is_directory(existing, ec))
        throw InputError(target.string(), "cannot create the output: '" + existing.string() +
                                              "' is a file, not a folder");
    if (::access(existing.c_str(), W_OK) != 0)
        throw InputError(target.string(), "output folder '" + existing.string() +
                                              "' is not writable: " + std::strerror(errno));
}

void createOutputFolder(const fs::path& target) {
    const fs::path folder = folderOf(target);
    std::error_code ec;
    if (fs::is_directory(folder, ec)) return;
    checkWritable(target);  // names a parent that is a file
    fs::create_directories(folder, ec);
    if (ec)
        throw InputError(target.string(), "cannot create the output folder '" + folder.string() +
                                              "': " + ec.message());
}

}  // namespace pbr
