// Frame ranges, shards and output patterns: expected values written out by hand.
#include "anim/frame_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "core/error.h"

namespace pbr::anim {
namespace {

TEST(FrameRange, ParsesRangesStepsAndSingleFrames) {
    const FrameRange r = parseFrameRange("10-20:5");
    EXPECT_EQ(r.first, 10);
    EXPECT_EQ(r.last, 20);
    EXPECT_EQ(r.step, 5);
    const FrameRange one = parseFrameRange("7");
    EXPECT_EQ(one.first, 7);
    EXPECT_EQ(one.last, 7);
    EXPECT_EQ(selectFrames(parseFrameRange("10-20:5"), 72, std::nullopt),
              (std::vector<int>{10, 15, 20}));
    EXPECT_EQ(selectFrames(parseFrameRange("0-6:4"), 72, std::nullopt), (std::vector<int>{0, 4}));
}

TEST(FrameRange, RejectsBadSyntaxAndEmptyRanges) {
    for (const char* bad : {"", "a-b", "3-", "-3", "5-2", "0-10:0", "0-10:x", "1.5", "0-10:2:3"})
        EXPECT_THROW(parseFrameRange(bad), InputError) << bad;
    try {
        parseFrameRange("5-2");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
    }
}

TEST(FrameRange, ReachingPastTheAnimationIsAnError) {
    EXPECT_THROW(selectFrames(parseFrameRange("0-72"), 72, std::nullopt), InputError);
    EXPECT_THROW(selectFrames(parseFrameRange("1"), 1, std::nullopt), InputError);
    EXPECT_EQ(selectFrames(std::nullopt, 3, std::nullopt), (std::vector<int>{0, 1, 2}));
}

TEST(Shard, ParsesOneBasedIndexOverCount) {
    const Shard s = parseShard("2/8");
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 8);
    for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/2/3", "-1/2"})
        EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(Shard, ShardsAreContiguousDisjointAndCoverEveryFrame) {
    for (int frames : {1, 2, 7, 72, 100})
        for (int count : {1, 2, 3, 8, 13}) {
            std::vector<int> all;
            size_t smallest = 1u << 30, largest = 0;
            for (int i = 1; i <= count; ++i) {
                const std::vector<int> part = selectFrames(std::nullopt, frames, Shard{i, count});
                smallest = std::min(smallest, part.size());
                largest = std::max(largest, part.size());
                for (size_t k = 1; k < part.size(); ++k)
                    EXPECT_EQ(part[k], part[k - 1] + 1);  // contiguous
                all.insert(all.end(), part.begin(), part.end());
            }
            std::vector<int> expected(static_cast<size_t>(frames));
            std::iota(expected.begin(), expected.end(), 0);
            EXPECT_EQ(all, expected)
                << frames << " frames, " << count << " shards";  // disjoint, ordered, complete
            EXPECT_LE(largest - smallest, 1u);
        }
    // A range with a step is split the same way: 0,10,...,70 over 3 shards.
    EXPECT_EQ(selectFrames(parseFrameRange("0-70:10"), 72, Shard{1, 3}), (std::vector<int>{0, 10}));
    EXPECT_EQ(selectFrames(parseFrameRange("0-70:10"), 72, Shard{2, 3}),
              (std::vector<int>{20, 30, 40}));
    EXPECT_EQ(selectFrames(parseFrameRange("0-70:10"), 72, Shard{3, 3}),
              (std::vector<int>{50, 60, 70}));
}

TEST(OutputPattern, HashRunsAndPrintfAreZeroPadded) {
    EXPECT_EQ(expandPattern("frames/helmet_####.png", 7).string(), "frames/helmet_0007.png");
    EXPECT_EQ(expandPattern("frames/helmet_##.png", 123).string(), "frames/helmet_123.png");
    EXPECT_EQ(expandPattern("frames/helmet_%04d.exr", 42).string(), "frames/helmet_0042.exr");
    EXPECT_EQ(expandPattern("f_%d.png", 42).string(), "f_42.png");
    EXPECT_EQ(expandPattern("out/{scene}/{scene}_###.png", 5, "box").string(),
              "out/box/box_005.png");
    EXPECT_EQ(expandPattern("100%%_#.png", 3).string(), "100%_3.png");
    EXPECT_EQ(expandPattern("still.png", 3).string(), "still.png");
    EXPECT_TRUE(hasFramePlaceholder("a_#.png"));
    EXPECT_TRUE(hasFramePlaceholder("a_%03d.png"));
    EXPECT_FALSE(hasFramePlaceholder("a.png"));
    EXPECT_FALSE(hasFramePlaceholder("100%%.png"));
}

TEST(OutputPattern, AmbiguousPatternsAreRejected) {
    EXPECT_THROW(checkPattern("a_##_##.png"), InputError);
    EXPECT_THROW(checkPattern("a_%04d_%d.png"), InputError);
    EXPECT_THROW(checkPattern("a_%s.png"), InputError);
    EXPECT_THROW(checkPattern("a_%4d.png"),
                 InputError);  // space-padded: not a file-name friendly frame number
    EXPECT_THROW(checkPattern("dir_##/a_##.png"), InputError);
    EXPECT_NO_THROW(checkPattern("out/{scene}_####.png"));
    EXPECT_NO_THROW(checkPattern("plain.exr"));
}

}  // namespace
}  // namespace pbr::anim
