#include "assets/gltf_file_access.h"

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.h"
#include "core/input_file.h"

namespace fs = std::filesystem;

namespace pbr::gltf {
namespace {

bool inside(const fs::path& path, const fs::path& root) {
    const fs::path rel = path.lexically_relative(root);
    return !rel.empty() && *rel.begin() != "..";
}

// The file a URI names after percent-decoding (as tinygltf decodes it), or why it may not be read.
std::string uriProblem(const std::string& uri, const FileAccess& access) {
    std::string decoded;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            decoded += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    if (decoded.find('\0') != std::string::npos) return "contains a NUL character";
    if (access.allowExternal) return "";
    const std::string allow = " (--allow-external-paths allows it)";
    const size_t colon = decoded.find(':');
    const size_t slash = decoded.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
        return "is a URI with a scheme ('" + decoded.substr(0, colon) +
               ":'); only relative paths inside the model's folder and data: URIs are read" + allow;
    if (fs::path(decoded).is_absolute())
        return "is an absolute path; only paths inside the model's folder are read" + allow;
    if (!inside((access.root / decoded).lexically_normal(), access.root))
        return "leads out of the model's folder " + access.root.string() + allow;
    return "";
}

// Bytes a base64 data URI decodes to; nullopt when it is not base64.
std::optional<size_t> base64Bytes(const std::string& uri) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
        return std::nullopt;
    size_t chars = uri.size() - comma - 1, padding = 0;
    for (size_t i = uri.size(); i > comma + 1 && uri[i - 1] == '=' && padding < 2; --i) ++padding;
    return chars / 4 * 3 - padding;
}

bool fileExists(const std::string& path, void*) {
    std::error_code ec;
    return fs::exists(path, ec);  // not fopen: opening a FIFO would block
}

std::string literalPath(const std::string& path, void*) {
    return path;
}

bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
              void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (!access.allowExternal && !access.filesRead.empty() && !inside(canonical, access.root)) {
        // The glTF itself is read first; everything after it must resolve inside its folder.
        if (access.violation.empty())
            access.violation = "'" + path + "' resolves to " + canonical.string() +
                               ", outside the model's folder " + access.root.string() +
                               " (--allow-external-paths reads it)";
        *err += access.violation;
        return false;
    }
    const std::string reason = notRegularFileReason(canonical);
    const std::uintmax_t size = reason.empty() ? fs::file_size(canonical, ec) : 0;
    if (!reason.empty() || ec || size > kMaxModelFileBytes) {
        *err += path + (reason.empty() ? " is larger than the 2 GiB ceiling for model files"
                                       : " " + reason);
        return false;
    }
    std::ifstream in(canonical, std::ios::binary);
    out->resize(size);
    if (!in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
        *err += "cannot read " + path;
        return false;
    }
    access.filesRead.push_back(canonical);
    return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err += "pbrender never writes glTF files";
    return false;
}

}  // namespace

tinygltf::FsCallbacks fileCallbacks(FileAccess& access) {
    return {&fileExists, &literalPath, &readFile, &refuseWrite, &access};
}

void checkUris(const std::string& file, const std::string& documentJson, const FileAccess& access) {
    const nlohmann::json doc = nlohmann::json::parse(documentJson, nullptr, false);
    if (!doc.is_object()) return;  // tinygltf reports what is wrong with it
    for (const char* kind : {"buffers", "images"}) {
        const auto list = doc.find(kind);
        if (list == doc.end() || !list->is_array()) continue;
        for (size_t i = 0; i < list->size(); ++i) {
            const nlohmann::json& item = (*list)[i];
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string uri = item["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) {  // decoded in memory; say early when it is short
                const std::optional<size_t> bytes = base64Bytes(uri);
                const auto declared = item.find("byteLength");
                if (bytes && declared != item.end() && declared->is_number_unsigned() &&
                    *bytes < declared->get<uint64_t>())
                    throw InputError(file, std::string(kind) + "[" + std::to_string(i) +
                                               "].uri: the data URI holds " +
                                               std::to_string(*bytes) + " bytes, byteLength says " +
                                               std::to_string(declared->get<uint64_t>()));
                continue;
            }
            const std::string problem = uriProblem(uri, access);
            if (!problem.empty())
                throw InputError(file, std::string(kind) + "[" + std::to_string(i) + "].uri '" +
                                           uri + "' " + problem);
        }
    }
}

}  // namespace pbr::gltf
