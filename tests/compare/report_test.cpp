// Reports: the HTML page embeds the three images, JUnit XML parses, JSON carries the verdict.
#include <fstream>
#include <sstream>

// pugixml ships inside OpenImageIO's headers; header-only mode compiles it into this test.
#define PUGIXML_HEADER_ONLY
#include <gtest/gtest.h>

#include <OpenImageIO/detail/pugixml/pugixml.hpp>

#include "compare/diff_map.h"
#include "compare/report.h"
#include "compare_test_util.h"
#include "image/image_io.h"

namespace pbr::compare {
namespace {

using testutil::pattern;
using testutil::ScratchDir;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

struct Case {
    CompareInputs inputs;
    CompareResult result;
};

Case failingCase() {
    Image ref = pattern(24, 16);
    Image cand = ref;
    cand.at(4, 4)[0] += 0.5f;
    CompareInputs in = makeCompareInputs(ref, cand, false);
    in.referencePath = "refs/a&b<1>.png";  // must be escaped
    in.candidatePath = "out/a.png";
    CompareResult r = compareImages(in, {});
    return {std::move(in), std::move(r)};
}

TEST(CompareReport, HtmlEmbedsReferenceCandidateAndDiff) {
    ScratchDir dir;
    const Case c = failingCase();
    writeHtmlReport(dir / "report.html", c.inputs, c.result);
    const std::string html = slurp(dir / "report.html");
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("id=\"ref\""), std::string::npos);
    EXPECT_NE(html.find("id=\"cand\""), std::string::npos);
    EXPECT_NE(html.find("id=\"diff\""), std::string::npos);
    EXPECT_NE(html.find("id=\"abs\""), std::string::npos);
    EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 5u);  // four images + the flip view
    EXPECT_NE(html.find("FAIL"), std::string::npos);
    EXPECT_NE(html.find("refs/a&amp;b&lt;1&gt;.png"), std::string::npos);
    EXPECT_EQ(html.find("a&b<1>"), std::string::npos);
    EXPECT_NE(html.find("mouseenter"), std::string::npos);
    EXPECT_NE(html.find("mean abs difference"), std::string::npos);
    EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // self-contained
}

TEST(CompareReport, EmbeddedPngDecodesToTheImage) {
    ScratchDir dir;
    const Image img = pattern(5, 3);  // 5*3*4 = 60 bytes: exercises base64 padding paths
    writeDisplayPng(dir / "p.png", img);
    const Image back = readImageRaw(dir / "p.png");
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.channels, 4);
    EXPECT_NEAR(back.at(2, 1)[0], img.at(2, 1)[0], 0.5f / 255.0f);
    const std::string uri = pngDataUri(img);
    EXPECT_EQ(uri.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u);  // the PNG signature
    EXPECT_EQ((uri.size() - std::string("data:image/png;base64,").size()) % 4, 0u);
}

TEST(CompareReport, JunitXmlIsWellFormed) {
    ScratchDir dir;
    const Case bad = failingCase();
    const Image img = pattern(8, 8);
    const CompareInputs okInputs = makeCompareInputs(img, img, false);
    const CompareResult ok = compareImages(okInputs, {});
    const std::vector<JunitCase> cases = {junitCase(bad.inputs, bad.result, 0.25),
                                          junitCase(okInputs, ok, 0.5)};
    writeJunitXml(dir / "junit.xml", "golden \"images\"", cases);
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_file((dir / "junit.xml").c_str());
    ASSERT_TRUE(parsed) << parsed.description() << "\n" << slurp(dir / "junit.xml");
    const pugi::xml_node suite = doc.child("testsuites").child("testsuite");
    EXPECT_STREQ(suite.attribute("name").value(), "golden \"images\"");
    EXPECT_EQ(suite.attribute("tests").as_int(), 2);
    EXPECT_EQ(suite.attribute("failures").as_int(), 1);
    int n = 0;
    for (pugi::xml_node tc : suite.children("testcase")) {
        ++n;
        EXPECT_STREQ(tc.attribute("classname").value(), "pbrender.compare");
        EXPECT_EQ(bool(tc.child("failure")), n == 1);
        EXPECT_NE(std::string(tc.child("system-out").text().get()).find("reference: "),
                  std::string::npos);
    }
    EXPECT_EQ(n, 2);
    EXPECT_NE(std::string(suite.first_child().child("failure").attribute("message").value())
                  .find("pixels"),
              std::string::npos);
}

TEST(CompareReport, JsonCarriesMetricsAndVerdict) {
    const Case c = failingCase();
    const nlohmann::json j = toJson(c.inputs, c.result, {});
    EXPECT_FALSE(j["pass"].get<bool>());
    EXPECT_EQ(j["metrics"]["failing"].get<int>(), 1);
    EXPECT_NEAR(j["metrics"]["max_abs"].get<double>(), 0.5, 1e-6);
    EXPECT_TRUE(j["flip"]["mean"].is_number());
    EXPECT_FALSE(j["reasons"].empty());
    const Image img = pattern(8, 8);
    const CompareInputs same = makeCompareInputs(img, img, false);
    EXPECT_TRUE(toJson(same, compareImages(same, {}), {})["metrics"]["psnr"].is_null());
}

TEST(CompareReport, HeatMapRunsFromBlackToPaleYellow) {
    FlipMap m{3, 1, {0.0f, 0.5f, 1.0f}};
    const Image h = heatMap(m, {1, 1, 0});
    EXPECT_LT(h.at(0, 0)[0] + h.at(0, 0)[1] + h.at(0, 0)[2], 0.05f);  // black
    EXPECT_GT(h.at(1, 0)[0], h.at(1, 0)[2] * 0.5f);                   // reddish purple
    EXPECT_FLOAT_EQ(h.at(2, 0)[0], 0.5f);                             // masked: grey
    const auto top = magma(1.0f);
    EXPECT_GT(top[0] + top[1], 1.9f);  // pale yellow
    EXPECT_GT(magma(0.75f)[0], magma(0.25f)[0]);
}

}  // namespace
}  // namespace pbr::compare
