#include "scene/scene_paths.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>

#include "core/input_file.h"
#include "scene/scene_diagnostics.h"

namespace fs = std::filesystem;

namespace pbr {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::vector<fs::path> splitColonList(const char* value) {
    std::vector<fs::path> out;
    if (!value) return out;
    std::string_view rest(value);
    while (!rest.empty()) {
        const size_t colon = rest.find(':');
        const std::string_view entry = rest.substr(0, colon);
        if (!entry.empty()) out.emplace_back(std::string(entry));
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    return out;
}

// Whether `p` is of `kind`; otherwise, when something else is there, says what in `wrongKind`.
bool exists(const fs::path& p, PathKind kind, std::string& wrongKind) {
    std::error_code ec;
    const std::string reason = notRegularFileReason(p);
    const bool found = kind == PathKind::File ? reason.empty() : fs::is_directory(p, ec);
    if (!found && wrongKind.empty() && reason != "not found")
        wrongKind = p.string() + " " + (kind == PathKind::File ? reason : "is not a directory");
    return found;
}

}  // namespace

fs::path absoluteNormal(const fs::path& p) {
    std::error_code ec;
    fs::path abs = fs::absolute(p, ec);
    if (ec) abs = p;
    return abs.lexically_normal();
}

bool assetRootFromEnvironment() {
    const char* env = std::getenv("PBRENDER_ASSET_ROOT");
    return env && *env;
}

fs::path assetRoot() {
    if (assetRootFromEnvironment()) return absoluteNormal(std::getenv("PBRENDER_ASSET_ROOT"));
    return absoluteNormal(PBRENDER_DEFAULT_ASSET_ROOT);
}

std::vector<fs::path> environmentSearchPath() {
    return splitColonList(std::getenv("PBRENDER_SEARCH_PATH"));
}

std::vector<SearchRoot> searchRoots(const fs::path& sourceFile, const SceneLoadOptions& options) {
    std::vector<SearchRoot> roots;
    if (sourceFile.empty()) roots.push_back({absoluteNormal(fs::current_path()), "current folder"});
    else roots.push_back({absoluteNormal(sourceFile).parent_path(), "scene folder"});
    for (const fs::path& p : options.searchPaths) roots.push_back({absoluteNormal(p), "--search-path"});
    for (const fs::path& p : environmentSearchPath())
        roots.push_back({absoluteNormal(p), "PBRENDER_SEARCH_PATH"});
    roots.push_back({assetRoot(), "asset root"});
    return roots;
}

ResolvedPath resolvePath(const std::vector<SearchRoot>& roots, const std::string& given,
                         PathKind kind) {
    ResolvedPath r;
    const fs::path p(given);
    if (p.is_absolute()) {
        r.lookedIn.push_back(p.lexically_normal().string());
        if (exists(p, kind, r.wrongKind)) r.path = p.lexically_normal();
        return r;
    }
    for (const SearchRoot& root : roots) {
        const fs::path candidate = (root.dir / p).lexically_normal();
        r.lookedIn.push_back(candidate.string() + " (" + root.label + ")");
        if (exists(candidate, kind, r.wrongKind)) {
            r.path = candidate;
            return r;
        }
    }
    return r;
}

std::string notFoundMessage(const std::string& given, PathKind kind, const ResolvedPath& r) {
    if (!r.wrongKind.empty())
        return r.wrongKind + "; expected " + (kind == PathKind::File ? "a file" : "a folder") +
               " for '" + given + "'";
    std::string msg = std::string(kind == PathKind::File ? "file" : "folder") + " '" + given +
                      "' not found; looked in: ";
    for (size_t i = 0; i < r.lookedIn.size(); ++i) msg += (i ? ", " : "") + r.lookedIn[i];
    if (!r.lookedIn.empty() && r.lookedIn.back().ends_with("(asset root)"))
        msg += std::string(" (the asset root is $PBRENDER_ASSET_ROOT, ") +
               (assetRootFromEnvironment() ? "set now" : "unset now, so the one built in is used") +
               "; more folders: --search-path, $PBRENDER_SEARCH_PATH)";
    return msg;
}

namespace {

// True if `name` is the whole stem or one of its '_'/'-'-separated words ("env_front_0").
bool stemNames(const std::string& stem, const std::string& name) {
    size_t start = 0;
    for (size_t i = 0; i <= stem.size(); ++i) {
        if (i == stem.size() || stem[i] == '_' || stem[i] == '-') {
            if (i - start == name.size() && stem.compare(start, i - start, name) == 0) return true;
            start = i + 1;
        }
    }
    return false;
}

}  // namespace

std::optional<std::vector<fs::path>> findCubeFaces(const fs::path& folder, std::string& problem) {
    static const std::array<std::array<const char*, 6>, 3> kNamings = {
        {{"px", "nx", "py", "ny", "pz", "nz"},
         {"posx", "negx", "posy", "negy", "posz", "negz"},
         {"right", "left", "top", "bottom", "front", "back"}}};  // GL order: right = +X, front = +Z
    static const std::array<const char*, 8> kExtensions = {".hdr", ".exr", ".png", ".jpg",
                                                           ".jpeg", ".tga", ".tif", ".tiff"};
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file(ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());

    std::string best;  // the problem with the naming that matched most faces
    int bestFound = -1;
    for (const auto& naming : kNamings) {
        std::vector<fs::path> faces;
        std::vector<std::string> missing, ambiguous;
        for (const char* face : naming) {
            std::vector<fs::path> matches;
            for (const fs::path& f : files) {
                const std::string ext = lower(f.extension().string());
                const bool image = std::find(kExtensions.begin(), kExtensions.end(), ext) !=
                                   kExtensions.end();
                if (image && stemNames(lower(f.stem().string()), face)) matches.push_back(f);
            }
            if (matches.empty()) missing.push_back(face);
            else if (matches.size() > 1) ambiguous.push_back(face);
            else faces.push_back(absoluteNormal(matches[0]));
        }
        if (missing.empty() && ambiguous.empty()) return faces;
        const int found = 6 - int(missing.size());
        if (found > bestFound) {
            bestFound = found;
            best = "cube map folder '" + folder.string() +
                   "' has no complete face set (px/nx/py/ny/pz/nz, posx/negx/posy/negy/posz/negz or "
                   "right/left/top/bottom/front/back)";
            if (!missing.empty()) best += "; missing: " + joinNames(missing);
            if (!ambiguous.empty()) best += "; more than one image for: " + joinNames(ambiguous);
        }
    }
    problem = best;
    return std::nullopt;
}

}  // namespace pbr
