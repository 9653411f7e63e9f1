// common/yaml_document: what a YAML file may make the program build (size, text, nodes with
// aliases expanded, depth), checked before yaml-cpp builds it; every refusal one line.
#include "common/yaml_document.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/yaml_params.hpp"
#include "tests/support/helpers.hpp"

namespace ob {
namespace {

std::string errorOf(const std::string& text, const YamlLimits& limits = {}) {
  return test::errorOf([&] { parseYamlDocument(text, "f.yaml", limits); });
}

//! A "billion laughs" document: `levels` anchors, each a list of ten aliases of the one before.
std::string aliasBomb(int levels) {
  std::string s = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += (k ? ", " : "") + prev;
    s += "]\n";
  }
  return s;
}

TEST(YamlDocument, ParsesOrdinaryDocumentsAsYamlCppDoes) {
  const YAML::Node n = parseYamlDocument("a: &x {b: [1, 2]}\nc: *x\nd: Bäume\n", "f.yaml");
  EXPECT_EQ(n["c"]["b"][1].as<int>(), 2);
  EXPECT_EQ(n["d"].as<std::string>(), "Bäume");
  EXPECT_TRUE(parseYamlDocument("", "f.yaml").IsNull());
}

TEST(YamlDocument, CountsAliasesAsTheNodesTheyRepeat) {
  // 1 + 11 + 101 + ... nodes: three levels fit in 2000, four do not.
  YamlLimits small;
  small.max_nodes = 2000;
  EXPECT_EQ(errorOf(aliasBomb(2), small), test::kNoError);
  EXPECT_EQ(errorOf(aliasBomb(3), small),
            "f.yaml:4: expected at most 2000 YAML nodes (aliases expanded), got more (an alias repeating a "
            "large node?)");
}

TEST(YamlDocument, RefusesTheBillionLaughsAtOnce) {
  // 10^9 nodes expanded; refused from the counts (an expansion would run into ctest's timeout).
  const std::string e = errorOf(aliasBomb(8));
  EXPECT_NE(e.find("f.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected at most 1000000 YAML nodes"), std::string::npos) << e;
}

TEST(YamlDocument, RefusesDeepNestingWithTheLimit) {
  std::string flow = "a: " + std::string(65, '[') + std::string(65, ']') + "\n";
  EXPECT_EQ(errorOf(flow), "f.yaml:1: expected lists and mappings nested at most 64 deep, got deeper");
  std::string ok = "a: " + std::string(63, '[') + std::string(63, ']') + "\n";
  EXPECT_EQ(errorOf(ok), test::kNoError);
  std::string block;
  for (int i = 0; i < 70; ++i) block += std::string(2 * i, ' ') + "k:\n";
  EXPECT_NE(errorOf(block).find("nested at most 64 deep"), std::string::npos);
}

TEST(YamlDocument, RefusesTextThatIsNotUtf8OrHasControlCharacters) {
  EXPECT_EQ(errorOf("a: 1\nname: caf\xe9\n"),
            "f.yaml:2: expected UTF-8 text, got the byte \\xe9 at column 10");
  EXPECT_EQ(errorOf(std::string("a: 1\nwor\0ld: 2\n", 15)),
            "f.yaml:2: expected text without control characters, got \\x00 at column 4");
  EXPECT_EQ(errorOf("a: \"\x1b[31m\"\n"),
            "f.yaml:1: expected text without control characters, got \\x1b at column 5");
  EXPECT_EQ(errorOf("a:\tb\r\n"), test::kNoError);  // tab and CR LF are whitespace
}

TEST(YamlDocument, RefusesControlCharactersThatOnlyEscapesPutIntoAScalar) {
  // Found by fuzz_scenario_loader: a double-quoted key with "\n" gave a UserError of two lines.
  EXPECT_EQ(errorOf("\"a\\nb\": 1\n"),
            "f.yaml:1: expected a key without control characters, got \"a\\x0ab\"");
  EXPECT_EQ(errorOf("k: \"x\\0y\"\n"), "f.yaml:1: expected text without control characters, got \"x\\x00y\"");
  EXPECT_EQ(errorOf("k: \"two\\nlines\\tok\"\nd: |\n  a\n  b\n"), test::kNoError);  // values may break lines
}

TEST(YamlDocument, RefusesKeysThatAreNotText) {
  // Found by fuzz_scenario_loader: `? a: b` as a key made yaml-cpp's as<string> throw later.
  EXPECT_EQ(errorOf("x: 1\n? a: b\n"), "f.yaml:2: expected a key that is text, got a mapping");
  EXPECT_EQ(errorOf("[a, b]: 1\n"), "f.yaml:1: expected a key that is text, got a list");
  EXPECT_EQ(errorOf("a: &k x\n*k : 2\n"), "f.yaml:2: expected a key that is text, got an alias");
  EXPECT_EQ(errorOf("a: [1, {b: 2}]\n"), test::kNoError);
}

TEST(YamlDocument, RefusesAFileLargerThanTheLimitBeforeReadingIt) {
  const auto path = std::filesystem::temp_directory_path() / "ob_yaml_document_large.yaml";
  { std::ofstream(path).put('a'); }
  std::filesystem::resize_file(path, 17u << 20);
  EXPECT_EQ(test::errorOf([&] { loadYamlDocument(path.string()); }),
            path.string() + ": expected a YAML file of at most 16777216 bytes, got 17825792");
  std::filesystem::remove(path);
}

TEST(YamlDocument, YamlParamsLoadsThroughIt) {
  EXPECT_EQ(test::errorOf([] { YamlParams::fromString("k: caf\xe9\n", "p.yaml"); }),
            "p.yaml:1: expected UTF-8 text, got the byte \\xe9 at column 7");
  EXPECT_NE(test::errorOf([] { YamlParams::fromString(aliasBomb(8), "p.yaml"); }).find("p.yaml:"),
            std::string::npos);
}

}  // namespace
}  // namespace ob
