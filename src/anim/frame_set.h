// Which frames a batch renders and where each goes: --frames A-B[:STEP], --frame N, --shard I/N
// and output patterns (helmet_####.png, helmet_%04d.png, {scene}). Pure functions, no device.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pbr::anim {

struct FrameRange {
    int first = 0;
    int last = 0;  // inclusive
    int step = 1;
};

// "A-B", "A-B:STEP" or "N". Throws InputError naming `flag` on bad syntax or an empty range.
FrameRange parseFrameRange(std::string_view text, std::string_view flag = "--frames");

struct Shard {
    int index = 1;  // 1-based
    int count = 1;
};

// "I/N" with 1 ≤ I ≤ N. Throws InputError naming --shard.
Shard parseShard(std::string_view text);

// The frames of `range` (or every frame 0..frameCount−1 when absent) that shard `shard` renders:
// the sorted list is cut into `count` contiguous blocks of sizes differing by at most one, block
// I−1 is this shard's. Deterministic, disjoint, and the shards' union is the whole list. Throws
// InputError when the range reaches past the animation's last frame.
std::vector<int> selectFrames(const std::optional<FrameRange>& range, int frameCount,
                              const std::optional<Shard>& shard);

// Whether a path holds a frame-number placeholder: one run of '#' or one printf %d / %0Nd.
bool hasFramePlaceholder(const std::filesystem::path& pattern);

// Throws InputError unless `pattern` has at most one placeholder and no other '%' directive.
void checkPattern(const std::filesystem::path& pattern);

// The pattern with the placeholder replaced by `frame` zero-padded to the run's length (#### or
// %04d; more digits when the number needs them) and every "{scene}" by `sceneName`.
std::filesystem::path expandPattern(const std::filesystem::path& pattern, int frame,
                                    std::string_view sceneName = {});

}  // namespace pbr::anim
