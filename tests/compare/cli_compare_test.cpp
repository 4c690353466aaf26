// `pbrender compare` through the executable, as CI runs it: reports that survive errors, folders
// and sequences, warn thresholds, the plain difference image, names, order, EXR vs PNG.
#define PUGIXML_HEADER_ONLY
#include <gtest/gtest.h>

#include <OpenImageIO/detail/pugixml/pugixml.hpp>
#include <nlohmann/json.hpp>

#include "cli/run_pbrender.h"
#include "compare/diff_map.h"
#include "compare_test_util.h"
#include "image/image_io.h"

namespace fs = std::filesystem;

namespace pbr::compare {
namespace {

using testutil::flat;
using testutil::pattern;
using testutil::ScratchDir;

std::string q(const fs::path& p) {
    return "'" + p.string() + "'";
}

struct Junit {
    pugi::xml_document doc;
    pugi::xml_node suite;
    explicit Junit(const fs::path& file) {
        EXPECT_TRUE(doc.load_file(file.c_str())) << file;
        suite = doc.child("testsuites").child("testsuite");
    }
    pugi::xml_node testcase(const std::string& name) const {
        return suite.find_child_by_attribute("testcase", "name", name.c_str());
    }
};

void png(const fs::path& file, const Image& img) {
    fs::create_directories(file.parent_path());
    writeDisplayPng(file, img);
}

Image withSpot(Image img, float delta) {
    img.at(3, 2)[1] = std::min(1.0f, img.at(3, 2)[1] + delta);
    return img;
}

TEST(CompareCli, MissingCandidateStillWritesJunitJsonAndHtml) {
    ScratchDir dir;
    png(dir / "ref.png", pattern(16, 16));
    const RunResult r = runPbrender(
        "compare " + q(dir / "ref.png") + " " + q(dir / "out" / "case1" / "candidate.png") +
        " --junit " + q(dir / "j.xml") + " --report " + q(dir / "r.html") + " --json");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "candidate.png")) << r.err;
    const Junit j(dir / "j.xml");
    EXPECT_EQ(j.suite.attribute("errors").as_int(), 1);
    const pugi::xml_node tc = j.testcase("candidate.png");
    ASSERT_TRUE(tc) << "default name: the candidate's file name";
    EXPECT_TRUE(tc.child("error"));
    EXPECT_TRUE(contains(tc.child("error").attribute("message").value(), "candidate.png"));
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["status"], "error");
    EXPECT_EQ(json["pass"], false);
    EXPECT_TRUE(contains(json["error"].get<std::string>(), "candidate.png"));
    EXPECT_TRUE(contains(readFile(dir / "r.html"), "ERROR"));
}

TEST(CompareCli, BadToleranceFileStillWritesAJunitError) {
    ScratchDir dir;
    png(dir / "a.png", pattern(8, 8));
    std::ofstream(dir / "tol.json") << R"({"threshold": "high"})";
    const RunResult r =
        runPbrender("compare " + q(dir / "a.png") + " " + q(dir / "a.png") + " --tolerance " +
                    q(dir / "tol.json") + " --junit " + q(dir / "j.xml") + " --name golden.x");
    EXPECT_EQ(r.exitCode, 2);
    const Junit j(dir / "j.xml");
    const pugi::xml_node tc = j.testcase("golden.x");
    ASSERT_TRUE(tc);
    EXPECT_TRUE(contains(tc.child("error").attribute("message").value(),
                         "tol.json:/threshold: expected a number"));
}

TEST(CompareCli, NameAndSuiteSetTheTestCase) {
    ScratchDir dir;
    png(dir / "out" / "helmet" / "candidate.png", pattern(8, 8));
    png(dir / "golden.png", pattern(8, 8));
    const RunResult r = runPbrender(
        "compare " + q(dir / "golden.png") + " " + q(dir / "out" / "helmet" / "candidate.png") +
        " --name helmet --suite renders.golden --junit " + q(dir / "j.xml"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Junit j(dir / "j.xml");
    EXPECT_STREQ(j.suite.attribute("name").value(), "renders.golden");
    const pugi::xml_node tc = j.testcase("helmet");
    ASSERT_TRUE(tc);
    EXPECT_STREQ(tc.attribute("classname").value(), "renders.golden");
}

TEST(CompareCli, FoldersAreMatchedByRelativePathInOneReport) {
    ScratchDir dir;
    const Image img = pattern(16, 16);
    png(dir / "ref" / "a.png", img);
    png(dir / "ref" / "sub" / "b.png", img);
    png(dir / "ref" / "only.png", img);
    png(dir / "cand" / "a.png", img);
    png(dir / "cand" / "sub" / "b.png", withSpot(img, 0.5f));
    png(dir / "cand" / "extra.png", img);
    const RunResult r = runPbrender("compare " + q(dir / "ref") + " " + q(dir / "cand") +
                                    " --junit " + q(dir / "j.xml") + " --report " +
                                    q(dir / "r.html") + " --diff " + q(dir / "diff") + " --json");
    EXPECT_EQ(r.exitCode, 2) << "a missing counterpart is an error\n" << r.err;
    const Junit j(dir / "j.xml");
    EXPECT_EQ(j.suite.attribute("tests").as_int(), 4);
    EXPECT_TRUE(j.testcase("a.png") && !j.testcase("a.png").child("failure") &&
                !j.testcase("a.png").child("error"));
    EXPECT_TRUE(j.testcase("sub/b.png").child("failure"));
    EXPECT_TRUE(contains(j.testcase("only.png").child("error").attribute("message").value(),
                         "missing candidate"));
    EXPECT_TRUE(contains(j.testcase("extra.png").child("error").attribute("message").value(),
                         "no reference"));
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["cases"].size(), 4u);
    EXPECT_EQ(json["counts"]["pass"], 1);
    EXPECT_EQ(json["counts"]["fail"], 1);
    EXPECT_EQ(json["counts"]["error"], 2);
    const std::string html = readFile(dir / "r.html");
    for (const char* name : {"a.png", "sub/b.png", "only.png", "extra.png"})
        EXPECT_TRUE(contains(html, name)) << name;
    EXPECT_TRUE(fs::is_regular_file(dir / "diff" / "a.png"));
    EXPECT_TRUE(fs::is_regular_file(dir / "diff" / "sub" / "b.png"));

    fs::remove(dir / "ref" / "only.png");
    fs::remove(dir / "cand" / "extra.png");
    png(dir / "cand" / "sub" / "b.png", img);
    const RunResult ok = runPbrender("compare " + q(dir / "ref") + " " + q(dir / "cand"));
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_TRUE(contains(ok.err, "2 comparisons: 2 passed")) << ok.err;
}

TEST(CompareCli, FrameSequencesAreMatchedByFrameNumber) {
    ScratchDir dir;
    const Image img = pattern(8, 8);
    for (int f : {1, 2, 10}) {
        char ref[32], cand[32];
        std::snprintf(ref, sizeof ref, "ref/f_%04d.png", f);
        std::snprintf(cand, sizeof cand, "out/%04d.png", f);
        png(dir / ref, img);
        png(dir / cand, f == 10 ? withSpot(img, 0.5f) : img);
    }
    std::ofstream(dir / "out" / "notes.txt") << "not a frame";
    const std::string args = " --junit " + q(dir / "j.xml");
    const RunResult r = runPbrender("compare " + q(dir / "ref" / "f_####.png") + " " +
                                    q(dir / "out" / "%04d.png") + args);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const Junit j(dir / "j.xml");
    EXPECT_EQ(j.suite.attribute("tests").as_int(), 3);
    EXPECT_TRUE(j.testcase("f_0010.png").child("failure"));
    EXPECT_FALSE(j.testcase("f_0001.png").child("failure"));
    EXPECT_EQ(
        runPbrender("compare " + q(dir / "ref" / "f_####.png") + " " + q(dir / "out")).exitCode, 2)
        << "a sequence against a folder";
}

TEST(CompareCli, WarnThresholdsHaveTheirOwnExitStatus) {
    ScratchDir dir;
    png(dir / "ref.png", pattern(16, 16));
    png(dir / "cand.png", withSpot(pattern(16, 16), 0.1f));
    const std::string pair =
        "compare " + q(dir / "ref.png") + " " + q(dir / "cand.png") + " --threshold 0.2 ";
    EXPECT_EQ(runPbrender(pair).exitCode, 0);
    const RunResult warn = runPbrender(pair + "--warn-threshold 0.01 --json");
    EXPECT_EQ(warn.exitCode, 3) << warn.err;
    EXPECT_TRUE(contains(warn.err, "WARN: ")) << warn.err;
    EXPECT_EQ(nlohmann::json::parse(warn.out)["status"], "warn");
    EXPECT_EQ(runPbrender(pair + "--warn-threshold 0.01 --warn-fraction 0.01").exitCode, 0)
        << "1 of 256 pixels allowed";
    std::ofstream(dir / "tol.json") << R"({"threshold": 0.2, "warn": {"threshold": 0.01}})";
    EXPECT_EQ(runPbrender("compare " + q(dir / "ref.png") + " " + q(dir / "cand.png") +
                          " --tolerance " + q(dir / "tol.json"))
                  .exitCode,
              3);
    EXPECT_EQ(runPbrender("compare " + q(dir / "ref.png") + " " + q(dir / "cand.png") +
                          " --warn-threshold 0.01")
                  .exitCode,
              1)
        << "failing beats warning";
}

TEST(CompareCli, DiffAbsIsThePlainScaledDifference) {
    ScratchDir dir;
    Image ref = flat(8, 8, 0.5f, 0.5f, 0.5f), cand = ref;
    cand.at(2, 5)[0] = 0.75f;
    writeExr(dir / "ref.exr", ref, {}, {true});
    writeExr(dir / "cand.exr", cand, {}, {true});
    const std::string pair =
        "compare " + q(dir / "ref.exr") + " " + q(dir / "cand.exr") + " --diff-abs ";
    ASSERT_EQ(runPbrender(pair + q(dir / "auto.png")).exitCode, 1);
    const Image autoScaled = readImageRaw(dir / "auto.png");
    EXPECT_FLOAT_EQ(autoScaled.at(2, 5)[0], 1.0f) << "the largest difference becomes white";
    EXPECT_FLOAT_EQ(autoScaled.at(2, 5)[1], 0.0f);
    EXPECT_FLOAT_EQ(autoScaled.at(0, 0)[0], 0.0f);
    ASSERT_EQ(runPbrender(pair + q(dir / "x2.png") + " --diff-scale 2").exitCode, 1);
    EXPECT_NEAR(readImageRaw(dir / "x2.png").at(2, 5)[0], 0.5f, 1.0f / 255.0f) << "0.25 x 2, 8-bit";
}

TEST(CompareCli, ReferenceComesFirstEverywhere) {
    ScratchDir dir;
    png(dir / "golden.png", pattern(8, 8));
    png(dir / "render.png", pattern(8, 8));
    const RunResult r =
        runPbrender("compare " + q(dir / "golden.png") + " " + q(dir / "render.png") +
                    " --json --report " + q(dir / "r.html"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string order =
        (dir / "golden.png").string() + " vs " + (dir / "render.png").string();
    EXPECT_TRUE(contains(r.err, "PASS: " + order)) << r.err;
    EXPECT_TRUE(contains(readFile(dir / "r.html"), order));
    EXPECT_LT(r.out.find("\"reference\""), r.out.find("\"candidate\"")) << r.out;
}

TEST(CompareCli, ExrAgainstPngIsNamedAsAKindMismatch) {
    ScratchDir dir;
    writeExr(dir / "a.exr", flat(8, 8, 0.5f, 0.5f, 0.5f), {}, {true});
    png(dir / "a.png", flat(8, 8, 0.5f, 0.5f, 0.5f));
    const RunResult r = runPbrender("compare " + q(dir / "a.exr") + " " + q(dir / "a.png"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "is scene-referred")) << r.err;
    EXPECT_TRUE(contains(r.err, "is display-referred")) << r.err;
    EXPECT_TRUE(contains(r.err, "compare EXR with EXR and PNG with PNG")) << r.err;
}

}  // namespace
}  // namespace pbr::compare
