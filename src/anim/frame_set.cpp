#include "anim/frame_set.h"

#include <charconv>
#include <cstdio>

#include "core/error.h"

namespace pbr::anim {
namespace {

std::optional<int> parseInt(std::string_view s) {
    int v = 0;
    if (s.empty()) return std::nullopt;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

// A placeholder found in a file name: [begin, end) and its zero-padding width.
struct Placeholder {
    size_t begin = 0, end = 0;
    int width = 0;
};

// Every '#'-run and %d/%0Nd in `name`; `bad` gets a '%' directive that is neither (%% is a literal
// %).
std::vector<Placeholder> placeholders(const std::string& name, std::string* bad = nullptr) {
    std::vector<Placeholder> found;
    for (size_t i = 0; i < name.size();) {
        if (name[i] == '#') {
            size_t j = i;
            while (j < name.size() && name[j] == '#') ++j;
            found.push_back({i, j, int(j - i)});
            i = j;
        } else if (name[i] == '%') {
            if (i + 1 < name.size() && name[i + 1] == '%') {
                i += 2;
                continue;
            }
            size_t j = i + 1;
            while (j < name.size() && name[j] >= '0' && name[j] <= '9') ++j;
            const std::string digits = name.substr(i + 1, j - i - 1);
            if (j < name.size() && name[j] == 'd' && (digits.empty() || digits[0] == '0')) {
                found.push_back({i, j + 1, digits.empty() ? 0 : std::stoi(digits)});
                i = j + 1;
            } else {
                if (bad && bad->empty()) *bad = name.substr(i, std::min(j + 1, name.size()) - i);
                i = j;
            }
        } else {
            ++i;
        }
    }
    return found;
}

}  // namespace

FrameRange parseFrameRange(std::string_view text, std::string_view flag) {
    const std::string where(flag);
    const std::string usage =
        "expected A-B, A-B:STEP or N (frame numbers >= 0), got '" + std::string(text) + "'";
    FrameRange r;
    std::string_view body = text;
    if (const size_t colon = text.find(':'); colon != std::string_view::npos) {
        const auto step = parseInt(text.substr(colon + 1));
        if (!step || *step < 1) throw InputError(where, usage + " (STEP must be >= 1)");
        r.step = *step;
        body = text.substr(0, colon);
    }
    const size_t dash = body.find('-');
    const auto first = parseInt(body.substr(0, dash));
    const auto last = dash == std::string_view::npos ? first : parseInt(body.substr(dash + 1));
    if (!first || !last || *first < 0 || *last < 0) throw InputError(where, usage);
    if (*last < *first)
        throw InputError(where, "empty frame range '" + std::string(text) + "' (B < A)");
    r.first = *first;
    r.last = *last;
    return r;
}

Shard parseShard(std::string_view text) {
    const size_t slash = text.find('/');
    const auto index = parseInt(text.substr(0, slash));
    const auto count =
        slash == std::string_view::npos ? std::nullopt : parseInt(text.substr(slash + 1));
    if (!index || !count || *count < 1 || *index < 1 || *index > *count)
        throw InputError(
            "--shard", "expected I/N with 1 <= I <= N (e.g. 2/8), got '" + std::string(text) + "'");
    return {*index, *count};
}

std::vector<int> selectFrames(const std::optional<FrameRange>& range, int frameCount,
                              const std::optional<Shard>& shard) {
    std::vector<int> frames;
    const FrameRange r = range.value_or(FrameRange{0, frameCount - 1, 1});
    if (r.last >= frameCount)
        throw InputError("--frames",
                         "frame " + std::to_string(r.last) +
                             " is past the last frame of the animation (" +
                             (frameCount == 1 ? std::string("the scene has one frame, 0")
                                              : "frames 0-" + std::to_string(frameCount - 1)) +
                             ")");
    for (int f = r.first; f <= r.last; f += r.step) frames.push_back(f);
    if (!shard) return frames;
    const size_t n = frames.size(), count = size_t(shard->count), i = size_t(shard->index - 1);
    const size_t begin = i * n / count, end = (i + 1) * n / count;
    return std::vector<int>(frames.begin() + long(begin), frames.begin() + long(end));
}

bool hasFramePlaceholder(const std::filesystem::path& pattern) {
    return !placeholders(pattern.filename().string()).empty();
}

void checkPattern(const std::filesystem::path& pattern) {
    std::string bad;
    const auto found = placeholders(pattern.filename().string(), &bad);
    if (!bad.empty())
        throw InputError(pattern.string(),
                         "unsupported '" + bad +
                             "' in the output name: frame numbers are "
                             "written as a run of '#' (####) or %04d; a literal '%' as %%");
    if (found.size() > 1)
        throw InputError(pattern.string(),
                         "more than one frame-number placeholder in the output name");
    if (placeholders(pattern.parent_path().string()).size() > 0)
        throw InputError(pattern.string(),
                         "the frame number may only appear in the file name, not in its folder");
}

std::filesystem::path expandPattern(const std::filesystem::path& pattern, int frame,
                                    std::string_view sceneName) {
    std::string name = pattern.filename().string();
    const auto found = placeholders(name);
    if (!found.empty()) {
        char digits[32];
        std::snprintf(digits, sizeof digits, "%0*d", found[0].width, frame);
        name = name.substr(0, found[0].begin) + digits + name.substr(found[0].end);
    }
    for (size_t at = name.find("%%"); at != std::string::npos; at = name.find("%%", at + 1))
        name.replace(at, 2, "%");
    std::filesystem::path out = pattern.parent_path() / name;
    std::string text = out.string();
    for (size_t at = text.find("{scene}"); at != std::string::npos;
         at = text.find("{scene}", at + sceneName.size()))
        text.replace(at, 7, sceneName);
    return text;
}

}  // namespace pbr::anim
