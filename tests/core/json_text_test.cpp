// core/json_text: the one JSON reader turns every nlohmann failure into a located InputError.
#include "core/json_text.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string errorOf(std::string_view text, pbr::JsonTextOptions options = {}) {
    try {
        pbr::parseJsonText(text, "f.json", options);
    } catch (const pbr::JsonTextError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a JsonTextError for " << text;
    return {};
}

TEST(JsonText, SyntaxErrorHasLineColumnAndPointer) {
    const std::string msg = errorOf("{\n  \"a\": [1,\n   }");
    EXPECT_THAT(msg, HasSubstr("f.json:3:4: syntax error"));
    EXPECT_THAT(msg, HasSubstr("(in /a/1)"));
    EXPECT_THAT(msg, Not(HasSubstr("json.exception")));
}

TEST(JsonText, OverflowNamesPointerAndPosition) {
    const std::string msg = errorOf(R"({"a": {"b~/c": [0, -2e400]}})");
    EXPECT_THAT(msg, HasSubstr("f.json:/a/b~0~1c/1: number '-2e400' does not fit a double"));
    EXPECT_THAT(msg, HasSubstr("line 1, column 20"));
    EXPECT_THAT(msg, Not(HasSubstr("json.exception")));
}

TEST(JsonText, CommentsOnlyWhenAllowed) {
    EXPECT_THAT(errorOf("{\"a\": 1 // x\n}"), HasSubstr("f.json:1:"));
    EXPECT_EQ(pbr::parseJsonText("{\"a\": 1 // x\n}", "f", {.allowComments = true})["a"], 1);
}

TEST(JsonText, ErrorIsAnInputErrorWithItsParts) {
    try {
        pbr::parseJsonText("[", "src");
        FAIL();
    } catch (const pbr::JsonTextError& e) {
        EXPECT_EQ(e.where(), "src:1:2");
        EXPECT_THAT(e.problem(), HasSubstr("unexpected end of input"));
        const pbr::InputError& base = e;
        EXPECT_EQ(std::string(base.what()), e.where() + ": " + e.problem());
    }
}

TEST(JsonText, PrefixIsStrippedAnywhere) {
    EXPECT_EQ(
        pbr::withoutJsonExceptionPrefix("x.gltf: [json.exception.parse_error.101] parse error"),
        "x.gltf: parse error");
}

TEST(JsonText, DumpReplacesInvalidUtf8InsteadOfThrowing) {
    const nlohmann::json j = std::string(
        "a\xff"
        "b");
    EXPECT_THROW((void)j.dump(), nlohmann::json::exception);
    EXPECT_EQ(pbr::dumpJson(j),
              "\"a\xEF\xBF\xBD"
              "b\"");
}

}  // namespace
