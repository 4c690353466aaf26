// The tolerance JSON format: what it accepts, and errors that point at the offending key.
#include "compare/tolerance.h"

#include <gtest/gtest.h>

#include <fstream>

#include "compare_test_util.h"
#include "core/error.h"

namespace pbr::compare {
namespace {

std::string parseError(const std::string& text) {
    try {
        parseTolerance(text, "tol.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Tolerance, ParsesEveryField) {
    const Tolerance t = parseTolerance(R"({
        "threshold": 0.016, "relative_threshold": 0.05, "fail_fraction": 0.01, "shift_radius": 1,
        "flip": {"mean": 0.01, "p95": 0.05, "p99": 0.1, "ppd": 40},
        "combine": "any-of", "compare_alpha": false})",
                                       "tol.json");
    EXPECT_FLOAT_EQ(*t.threshold, 0.016f);
    EXPECT_FLOAT_EQ(*t.relativeThreshold, 0.05f);
    EXPECT_DOUBLE_EQ(*t.failFraction, 0.01);
    EXPECT_EQ(*t.shiftRadius, 1);
    EXPECT_DOUBLE_EQ(*t.flipMean, 0.01);
    EXPECT_DOUBLE_EQ(*t.flipP95, 0.05);
    EXPECT_DOUBLE_EQ(*t.flipP99, 0.1);
    EXPECT_FLOAT_EQ(*t.pixelsPerDegree, 40.0f);
    EXPECT_EQ(*t.combine, Combine::AnyOf);
    EXPECT_FALSE(*t.compareAlpha);
}

TEST(Tolerance, EmptyObjectMeansExactPixels) {
    const Tolerance t = parseTolerance("{}", "tol.json");
    EXPECT_TRUE(usesPixelCheck(t));
    const PixelCompareOptions o = pixelOptions(t);
    EXPECT_EQ(o.threshold, 0.0f);
    EXPECT_EQ(o.shiftRadius, 0);
    EXPECT_EQ(o.channels, 4);
}

TEST(Tolerance, FlipOnlyToleranceSkipsThePixelCheck) {
    EXPECT_FALSE(usesPixelCheck(parseTolerance(R"({"flip": {"mean": 0.02}})", "tol.json")));
}

TEST(Tolerance, ErrorsNameTheFileAndPointer) {
    EXPECT_NE(parseError("{ not json").find("tol.json:1:4: syntax error"), std::string::npos);
    EXPECT_NE(parseError(R"({"threshold": 1e999})")
                  .find("tol.json:/threshold: number '1e999' does not fit a double"),
              std::string::npos);
    EXPECT_NE(parseError("[1, 2]").find("expected a JSON object"), std::string::npos);
    EXPECT_NE(
        parseError(R"({"treshold": 0.1})")
            .find(
                "tol.json:/treshold: unknown tolerance key 'treshold' (did you mean 'threshold'?)"),
        std::string::npos);
    EXPECT_NE(parseError(R"({"flip": {"p90": 0.1}})").find("tol.json:/flip/p90"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"threshold": "0.1"})").find("tol.json:/threshold: expected a number"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"flip": 3})").find("tol.json:/flip: expected an object"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"shift_radius": 1.5})").find("/shift_radius: expected an integer"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"combine": "some-of"})").find("/combine"), std::string::npos);
    EXPECT_NE(parseError(R"({"compare_alpha": 1})").find("/compare_alpha"), std::string::npos);
}

TEST(Tolerance, RejectsOutOfRangeValues) {
    EXPECT_NE(parseError(R"({"fail_fraction": 1.5})").find("fail fraction must be in [0, 1]"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"threshold": -0.1})").find("threshold"), std::string::npos);
    EXPECT_NE(parseError(R"({"flip": {"mean": 2}})").find("FLIP mean"), std::string::npos);
    EXPECT_NE(parseError(R"({"shift_radius": -1})").find("shift radius"), std::string::npos);
}

TEST(Tolerance, FlagsOverlayTheFile) {
    Tolerance file = parseTolerance(R"({"threshold": 0.1, "fail_fraction": 0.2})", "tol.json");
    Tolerance flags;
    flags.threshold = 0.5f;
    const Tolerance t = overlay(file, flags);
    EXPECT_FLOAT_EQ(*t.threshold, 0.5f);
    EXPECT_DOUBLE_EQ(*t.failFraction, 0.2);
}

TEST(Tolerance, ReadsFilesAndNamesMissingOnes) {
    testutil::ScratchDir dir;
    EXPECT_THROW(readToleranceFile(dir / "missing.json"), InputError);
    { std::ofstream(dir / "t.json") << R"({"flip": {"p99": 0.2}})"; }
    EXPECT_DOUBLE_EQ(*readToleranceFile(dir / "t.json").flipP99, 0.2);
    { std::ofstream(dir / "bad.json") << R"({"flip": {"p99": "x"}})"; }
    try {
        readToleranceFile(dir / "bad.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "bad.json").string() + ":/flip/p99"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace pbr::compare
