// common/text: UTF-8 validation, control characters, one-line messages; common/json_text: JSON
// that cannot throw on bad text.
#include "common/text.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/json_text.hpp"
#include "tests/support/helpers.hpp"

namespace ob {
namespace {

constexpr auto npos = std::string_view::npos;

TEST(Text, AcceptsUtf8AndFindsTheFirstBadByte) {
  EXPECT_EQ(firstInvalidUtf8("plain ascii"), npos);
  EXPECT_EQ(firstInvalidUtf8("Kirschbäume → 10 m² 🌳"), npos);
  EXPECT_EQ(firstInvalidUtf8("caf\xe9"), 3u);             // Latin-1
  EXPECT_EQ(firstInvalidUtf8("a\xc0\xaf"), 1u);           // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("a\xed\xa0\x80"), 1u);       // UTF-16 surrogate U+D800
  EXPECT_EQ(firstInvalidUtf8("a\xf4\x90\x80\x80"), 1u);   // above U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("ab\xe2\x82"), 2u);          // cut short
  EXPECT_EQ(firstInvalidUtf8("\xef\xbb\xbfname"), npos);  // a byte order mark is UTF-8
}

TEST(Text, FindsControlCharactersButTabAndOptionalLineBreaks) {
  EXPECT_EQ(firstControlChar("a\tb"), npos);
  EXPECT_EQ(firstControlChar("a\nb"), 1u);
  EXPECT_EQ(firstControlChar("a\nb\r\n", true), npos);
  EXPECT_EQ(firstControlChar(std::string_view("ab\0c", 4)), 2u);
  EXPECT_EQ(firstControlChar("x\x7f"), 1u);
  EXPECT_EQ(firstControlChar("x\xc2\x85y"), 1u);    // NEL, a C1 control
  EXPECT_EQ(firstControlChar("x\xc2\xa0y"), npos);  // no-break space is text
}

TEST(Text, EscapesEverythingThatCouldSplitOrGarbleALine) {
  EXPECT_EQ(escapeForMessage(std::string_view("wor\0ld", 6)), "wor\\x00ld");
  EXPECT_EQ(escapeForMessage("a\nb\rc\td"), "a\\x0ab\\x0dc\td");  // a tab does not break the line
  EXPECT_EQ(escapeForMessage("caf\xe9 \xc2\x85"), "caf\\xe9 \\xc2\\x85");
  EXPECT_EQ(escapeForMessage("Bäume → ok \\x41"), "Bäume → ok \\x41");
}

TEST(Text, RequireTextNamesWhereAndShowsTheTextEscaped) {
  EXPECT_EQ(test::errorOf([] { requireText("fine.yaml", "arg"); }), test::kNoError);
  EXPECT_EQ(test::errorOf([] { requireText("b\xe9.yaml", "suite/b\xe9.yaml: name"); }),
            "suite/b\xe9.yaml: name: expected UTF-8 text without control characters, got \"b\\xe9.yaml\"");
}

TEST(JsonText, DumpsTextThatIsNotUtf8WithoutThrowingAndValidTextAsDumpDoes) {
  nlohmann::json bad = {{"name", "caf\xe9"}};
  EXPECT_THROW((void)bad.dump(), nlohmann::json::type_error);  // what a run's records used to hit
  EXPECT_EQ(dumpJson(bad), "{\"name\":\"caf\xef\xbf\xbd\"}");
  nlohmann::ordered_json good = {{"z", "Bäume"}, {"a", 1.5}};
  EXPECT_EQ(dumpJson(good, 2), good.dump(2));
  EXPECT_EQ(dumpJson(good), good.dump());
}

}  // namespace
}  // namespace ob
