#include "common/yaml_params.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "tests/support/helpers.hpp"

namespace ob {
namespace {

using test::errorOf;

const char* kDoc = R"(world:
  rows:
    count: 4
    spacing: 5.5
  name: orchard
  flags: [1, 2, 3]
  enabled: true
  patches:
    - kind: grass
    - 7
)";

TEST(YamlParams, ReadsTypedValuesAndDefaults) {
  auto root = YamlParams::fromString(kDoc, "s.yaml");
  auto rows = root.child("world").child("rows");
  EXPECT_EQ(rows.get<int>("count", 0), 4);
  EXPECT_DOUBLE_EQ(rows.get<double>("spacing", 0.0), 5.5);
  EXPECT_DOUBLE_EQ(rows.get<double>("missing", 1.25), 1.25);
  EXPECT_EQ(root.child("world").get<std::string>("name", ""), "orchard");
  EXPECT_TRUE(root.child("world").get<bool>("enabled", false));
  EXPECT_EQ(root.child("world").getList<int>("flags", {}), (std::vector<int>{1, 2, 3}));
  // An absent section reads as defaults.
  EXPECT_EQ(root.child("nothing").get<int>("x", 9), 9);
}

TEST(YamlParams, WrongTypeNamesFileLineKeyAndValue) {
  auto root = YamlParams::fromString(kDoc, "s.yaml");
  auto world = root.child("world");
  EXPECT_EQ(errorOf([&] { world.get<int>("name", 0); }),
            "s.yaml:5: world.name: expected an integer, got \"orchard\"");
  EXPECT_EQ(errorOf([&] { world.child("rows").get<int>("spacing", 0); }),
            "s.yaml:4: world.rows.spacing: expected an integer, got \"5.5\"");
  EXPECT_EQ(errorOf([&] { world.child("rows").get<unsigned>("count", 0); }), test::kNoError);
  EXPECT_EQ(errorOf([&] { world.child("name"); }),
            "s.yaml:5: world.name: expected a mapping, got \"orchard\"");
}

TEST(YamlParams, RangeChoiceAndMissing) {
  auto rows = YamlParams::fromString(kDoc, "s.yaml").child("world").child("rows");
  EXPECT_EQ(errorOf([&] { rows.getInRange<int>("count", 1, 5, 10); }),
            "s.yaml:3: world.rows.count: expected an integer in [5, 10], got \"4\"");
  EXPECT_EQ(errorOf([&] { rows.require<double>("width"); }),
            "s.yaml:3: world.rows.width: missing key (expected a number)");
  EXPECT_EQ(errorOf([&] {
              rows.getChoice("spacing", "a", {"a", "b"});
            }),
            "s.yaml:4: world.rows.spacing: expected one of: a, b, got \"5.5\"");
}

TEST(YamlParams, ChildListReportsElementPath) {
  auto world = YamlParams::fromString(kDoc, "s.yaml").child("world");
  EXPECT_EQ(errorOf([&] { world.childList("patches"); }),
            "s.yaml:10: world.patches[1]: expected a mapping, got \"7\"");
}

TEST(YamlParams, UnknownKeys) {
  auto rows = YamlParams::fromString(kDoc, "s.yaml").child("world").child("rows");
  rows.get<int>("count", 0);
  EXPECT_EQ(rows.unusedKeys(), std::vector<std::string>{"spacing"});
  EXPECT_EQ(errorOf([&] { rows.rejectUnknownKeys(); }),
            "s.yaml:4: world.rows.spacing: unknown key (expected one of: count)");
  rows.markUsed("spacing");
  EXPECT_NO_THROW(rows.rejectUnknownKeys());
}

TEST(YamlParams, SyntaxErrorAndMissingFile) {
  EXPECT_EQ(errorOf([] { YamlParams::fromString("a: [1, 2\nb: 3\n", "x.yaml"); }).rfind("x.yaml:", 0), 0U);
  EXPECT_EQ(errorOf([] { YamlParams::loadFile("/nonexistent/dir/p.yaml"); }),
            "/nonexistent/dir/p.yaml: cannot open file");
  EXPECT_EQ(errorOf([] { YamlParams::fromString("- 1\n- 2\n", "l.yaml"); }),
            "l.yaml:1: expected a YAML mapping at the top level");
}

TEST(YamlParams, PathThatIsNotAReadableFile) {
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(errorOf([&] { YamlParams::loadFile(dir); }), dir + ": cannot read file (it is a directory)");
  // Opens, then fails on the first read (EIO): the stream's exception becomes a UserError too.
  const std::string msg = errorOf([] { YamlParams::loadFile("/proc/self/mem"); });
  EXPECT_EQ(msg.rfind("/proc/self/mem: cannot", 0), 0U) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(YamlParams, RejectsDuplicateKeysAnywhere) {
  EXPECT_EQ(errorOf([] {
              YamlParams::fromString("ground:\n  size: [10, 10]\nground:\n  size: [20, 20]\n", "d.yaml");
            }),
            "d.yaml:3: ground: duplicate key (first given at line 1)");
  EXPECT_EQ(
      errorOf([] { YamlParams::fromString("world:\n  rows:\n    count: 4\n    count: 5\n", "d.yaml"); }),
      "d.yaml:4: world.rows.count: duplicate key (first given at line 3)");
  EXPECT_EQ(errorOf([] { YamlParams::fromString("a:\n  - {x: 1, y: 2}\n  - {x: 1, x: 2}\n", "d.yaml"); }),
            "d.yaml:3: a[1].x: duplicate key (first given at line 3)");
  // The same key in different mappings is fine.
  EXPECT_NO_THROW(YamlParams::fromString("a: {x: 1}\nb: {x: 1}\nc: [{x: 1}, {x: 2}]\n", "ok.yaml"));
  // A file goes through the same check.
  const std::string path = ::testing::TempDir() + "/ob_dup_keys.yaml";
  { std::ofstream(path) << "seed: 1\nname: a\nseed: 2\n"; }
  EXPECT_EQ(errorOf([&] { YamlParams::loadFile(path); }),
            path + ":3: seed: duplicate key (first given at line 1)");
  std::remove(path.c_str());
}

TEST(YamlParams, RejectsNonFiniteNumbers) {
  auto p = YamlParams::fromString("x: .nan\n", "n.yaml");
  EXPECT_EQ(errorOf([&] { p.get<double>("x", 0.0); }), "n.yaml:1: x: expected a finite number, got \".nan\"");
}

}  // namespace
}  // namespace ob
