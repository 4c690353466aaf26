#include "compare/compare_pairs.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>

#include "core/error.h"

namespace fs = std::filesystem;

namespace pbr::compare {
namespace {

constexpr const char* kImageExtensions[] = {".exr", ".hdr",  ".png", ".jpg", ".jpeg",
                                            ".tif", ".tiff", ".tga", ".bmp"};

bool isImage(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return std::find(std::begin(kImageExtensions), std::end(kImageExtensions), ext) !=
           std::end(kImageExtensions);
}

// Relative path → file, for every image under `dir`.
std::map<std::string, fs::path> imagesIn(const fs::path& dir) {
    std::map<std::string, fs::path> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code fileEc;
        if (it->is_regular_file(fileEc) && isImage(it->path()))
            out[it->path().lexically_relative(dir).generic_string()] = it->path();
    }
    return out;
}

// The file-name pattern as a regex with one group for the frame number: "f_####.png" →
// "f_([0-9]{4,})\.png"; "%04d" → "([0-9]{4,})", "%d" → "([0-9]+)".
std::regex framePattern(const std::string& name) {
    std::string re;
    for (size_t i = 0; i < name.size();) {
        if (name[i] == '#') {
            size_t n = 0;
            while (i < name.size() && name[i] == '#') ++n, ++i;
            re += "([0-9]{" + std::to_string(n) + ",})";
            continue;
        }
        std::smatch m;
        const std::string rest = name.substr(i);
        if (std::regex_search(rest, m, std::regex("^%0?([0-9]*)d"))) {
            const std::string width = m[1].str();
            re += width.empty() ? "([0-9]+)" : "([0-9]{" + width + ",})";
            i += size_t(m.length(0));
            continue;
        }
        if (std::string("\\^$.|?*+()[]{}").find(name[i]) != std::string::npos) re += '\\';
        re += name[i++];
    }
    return std::regex(re);
}

// Frame number → file, for the files in the pattern's folder that match it.
std::map<long long, fs::path> framesOf(const fs::path& pattern) {
    std::map<long long, fs::path> out;
    const fs::path dir = pattern.parent_path().empty() ? fs::path(".") : pattern.parent_path();
    const std::regex re = framePattern(pattern.filename().string());
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        std::smatch m;
        const std::string name = e.path().filename().string();
        if (std::regex_match(name, m, re))
            out[std::stoll(m[1].str())] = pattern.parent_path() / name;
    }
    return out;
}

template <class Key>
std::vector<ImagePair> pairUp(const std::map<Key, fs::path>& refs,
                              const std::map<Key, fs::path>& cands,
                              const std::function<std::string(const Key&, const fs::path&)>& nameOf,
                              const std::function<fs::path(const Key&, bool reference)>& expected) {
    std::vector<ImagePair> pairs;
    for (const auto& [key, ref] : refs) {
        const auto it = cands.find(key);
        ImagePair p{nameOf(key, ref), ref, it == cands.end() ? expected(key, false) : it->second};
        p.candidateMissing = it == cands.end();
        pairs.push_back(p);
    }
    for (const auto& [key, cand] : cands)
        if (!refs.count(key))
            pairs.push_back({nameOf(key, cand), expected(key, true), cand, true, false});
    std::sort(pairs.begin(), pairs.end(),
              [](const ImagePair& a, const ImagePair& b) { return a.name < b.name; });
    return pairs;
}

// The file a pattern names for `frame` (for the message about a missing one).
fs::path frameFile(const fs::path& pattern, long long frame) {
    std::string name = pattern.filename().string();
    const size_t hash = name.find('#');
    if (hash != std::string::npos) {
        size_t n = 0;
        while (hash + n < name.size() && name[hash + n] == '#') ++n;
        std::string digits = std::to_string(frame);
        if (digits.size() < n) digits.insert(0, n - digits.size(), '0');
        name.replace(hash, n, digits);
    }
    return pattern.parent_path() / name;
}

}  // namespace

bool isSequencePattern(const fs::path& p) {
    const std::string name = p.filename().string();
    return name.find('#') != std::string::npos || std::regex_search(name, std::regex("%0?[0-9]*d"));
}

PairSet matchInputs(const fs::path& reference, const fs::path& candidate) {
    std::error_code ec;
    const bool refDir = fs::is_directory(reference, ec), candDir = fs::is_directory(candidate, ec);
    const bool refSeq = isSequencePattern(reference), candSeq = isSequencePattern(candidate);
    auto kind = [](bool dir, bool seq) {
        return dir ? "a folder" : seq ? "a frame sequence" : "a file";
    };
    if (refDir != candDir || refSeq != candSeq)
        throw InputError(candidate.string(),
                         std::string("the reference '") + reference.string() + "' is " +
                             kind(refDir, refSeq) + " but the candidate is " +
                             kind(candDir, candSeq) +
                             ": compare a file with a file, a folder with a folder, a sequence "
                             "(frames/####.png) with a sequence");
    PairSet set;
    if (refDir) {
        set.many = true;
        const auto refs = imagesIn(reference), cands = imagesIn(candidate);
        if (refs.empty())
            throw InputError(reference.string(), "the reference folder holds no images");
        set.pairs = pairUp<std::string>(
            refs, cands, [](const std::string& rel, const fs::path&) { return rel; },
            [&](const std::string& rel, bool ref) { return (ref ? reference : candidate) / rel; });
        return set;
    }
    if (refSeq) {
        set.many = true;
        const auto refs = framesOf(reference), cands = framesOf(candidate);
        if (refs.empty())
            throw InputError(reference.string(), "no file matches the reference frame pattern");
        set.pairs = pairUp<long long>(
            refs, cands, [](long long, const fs::path& file) { return file.filename().string(); },
            [&](long long frame, bool ref) {
                return frameFile(ref ? reference : candidate, frame);
            });
        return set;
    }
    set.pairs.push_back({"", reference, candidate});
    return set;
}

}  // namespace pbr::compare
