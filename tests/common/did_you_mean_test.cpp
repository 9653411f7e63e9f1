// The "did you mean" helper (common/did_you_mean.hpp) and the two key-checking rules of
// YamlParams built on it: the project's (rejectUnknownKeys: errors) and Nav2's (checkNav2Keys:
// misspellings are errors, other keys warnings), and Nav2's plugin lists (common/nav2_plugins.hpp).
#include "common/did_you_mean.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include "common/nav2_plugins.hpp"
#include "common/yaml_params.hpp"
#include "tests/support/helpers.hpp"

namespace ob {
namespace {

using test::errorOf;

TEST(DidYouMean, EditDistanceCountsTranspositionsAsOne) {
  EXPECT_EQ(editDistance("", ""), 0U);
  EXPECT_EQ(editDistance("abc", ""), 3U);
  EXPECT_EQ(editDistance("densty", "density"), 1U);
  EXPECT_EQ(editDistance("wdith", "width"), 1U);  // adjacent transposition
  EXPECT_EQ(editDistance("tolerence", "tolerance"), 1U);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3U);
  EXPECT_EQ(editDistance("miss_rate", "miss_rate"), 0U);
}

TEST(DidYouMean, OnlyCloseCandidatesAreSuggested) {
  const std::vector<std::string> keys = {"miss_rate", "latency", "boundary_px", "instance_drop_rate"};
  EXPECT_EQ(closestMatch("mis_rate", keys).value_or("-"), "miss_rate");
  EXPECT_EQ(closestMatch("miss_rat", keys).value_or("-"), "miss_rate");
  EXPECT_EQ(closestMatch("latncy", keys).value_or("-"), "latency");
  EXPECT_EQ(closestMatch("instanse_drop_rat", keys).value_or("-"), "instance_drop_rate");  // 2 of 17
  EXPECT_FALSE(closestMatch("miss_rate", keys)) << "a known key is no misspelling";
  EXPECT_FALSE(closestMatch("segmenter", keys));
  EXPECT_FALSE(closestMatch("ab", {"xy", "a"})) << "short words need a short distance to a long enough key";
  EXPECT_FALSE(closestMatch("max_cycles_factor", {"max_iterations", "tolerance"}));
  EXPECT_EQ(didYouMean("w_smoth", {"w_smooth", "w_data"}), "did you mean `w_smooth`?");
  EXPECT_EQ(didYouMean("colour", {"w_smooth", "w_data"}), "");
}

//! Captures what spdlog's default logger writes while alive.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    spdlog::set_default_logger(
        std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(log_)));
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  std::string text() const { return log_.str(); }

 private:
  std::ostringstream log_;
  std::shared_ptr<spdlog::logger> previous_;
};

TEST(YamlParamsKeys, TheProjectsRuleIsAnErrorWithAHint) {
  const auto oracle =
      YamlParams::fromString("oracle:\n  mis_rate: 0.1\n  latency: 0.0\n", "s.yaml").child("oracle");
  oracle.get("miss_rate", 0.0);
  oracle.get("latency", 0.0);
  EXPECT_EQ(errorOf([&] { oracle.rejectUnknownKeys(); }),
            "s.yaml:2: oracle.mis_rate: unknown key, did you mean `miss_rate`? (expected one of: latency, "
            "miss_rate)");
}

TEST(YamlParamsKeys, Nav2sRuleErrsOnMisspellingsAndWarnsOnceOnTheRest) {
  const auto doc = YamlParams::fromString(R"(GridBased:
  tolerance: 0.5
  max_cycles_factor: 4
  use_sim_time: true
  my_own_setting: 1
  max_cycle_factor: 4
)",
                                          "n.yaml");
  const YamlParams g = doc.child("GridBased");
  g.get("tolerance", 0.0);
  LogCapture log;
  EXPECT_EQ(errorOf([&] { g.checkNav2Keys({"max_cycles_factor"}, {"use_sim_time"}); }), test::kNoError);
  const std::string text = log.text();
  EXPECT_NE(
      text.find(
          "n.yaml:3: GridBased.max_cycles_factor: a Nav2 parameter this project does not model, ignored"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("n.yaml:5: GridBased.my_own_setting: unknown parameter, ignored (Nav2 ignores parameters "
                "nobody declares)"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("n.yaml:6: GridBased.max_cycle_factor: unknown parameter, ignored (Nav2 ignores parameters "
                "nobody declares); did you mean `max_cycles_factor`?"),
      std::string::npos)
      << text;
  EXPECT_EQ(text.find("use_sim_time"), std::string::npos) << "no-effect keys are silent\n" << text;
  {
    LogCapture again;
    g.checkNav2Keys({"max_cycles_factor"}, {"use_sim_time"});
    EXPECT_EQ(again.text(), "") << "once per file and key";
  }
  const YamlParams typo =
      YamlParams::fromString("GridBased:\n  tolerence: 0.5\n", "t.yaml").child("GridBased");
  typo.get("tolerance", 0.0);
  EXPECT_EQ(
      errorOf([&] { typo.checkNav2Keys(); }),
      "t.yaml:2: GridBased.tolerence: unknown key, did you mean `tolerance`? (expected one of: tolerance)");
}

TEST(Nav2Plugins, BothSpellingsOfATypeNameOneClass) {
  EXPECT_EQ(canonicalPluginType("nav2_smac_planner/SmacPlanner2D"), "nav2_smac_planner::SmacPlanner2D");
  EXPECT_EQ(canonicalPluginType("nav2_smac_planner::SmacPlanner2D"), "nav2_smac_planner::SmacPlanner2D");
  EXPECT_TRUE(samePluginType("nav2_behaviors/Spin", "nav2_behaviors::Spin"));
  EXPECT_FALSE(samePluginType("nav2_behaviors/Spin", "nav2_behaviors::Wait"));
}

TEST(Nav2Plugins, ListsReadAsNav2sServersReadThem) {
  const auto server = [](const std::string& body) {
    return YamlParams::fromString("s:\n" + body, "p.yaml").child("s");
  };
  // Absent: the default ids with the default type.
  auto plugins = readNav2Plugins(server("  other: 1\n"), "planner_plugins", {"GridBased"},
                                 "nav2_navfn_planner/NavfnPlanner");
  ASSERT_EQ(plugins.size(), 1U);
  EXPECT_EQ(plugins[0].id, "GridBased");
  EXPECT_EQ(plugins[0].type, "nav2_navfn_planner/NavfnPlanner");
  // Listed, with types; Humble's single-string progress_checker_plugin.
  plugins = readNav2Plugins(server("  progress_checker_plugin: pc\n  pc:\n    plugin: a::B\n"),
                            "progress_checker_plugin", {"progress_checker"}, "x::Y");
  ASSERT_EQ(plugins.size(), 1U);
  EXPECT_EQ(plugins[0].id, "pc");
  EXPECT_EQ(plugins[0].type, "a::B");
  EXPECT_EQ(errorOf([&] { readNav2Plugins(server("  l: [a]\n"), "l", {"d"}, "x::Y"); }),
            "p.yaml:2: s.a.plugin: missing key (expected the plugin type of \"a\", listed in s.l; Nav2 has a "
            "default for \"d\" alone)");
  EXPECT_EQ(errorOf([&] { readNav2Plugins(server("  l: []\n"), "l", {"d"}, "x::Y"); }),
            "p.yaml:2: s.l: expected a list of plugin ids, e.g. [\"d\"], got a list");
  EXPECT_EQ(errorOf([&] { readNav2Plugins(server("  l: [d, d]\n"), "l", {"d"}, "x::Y"); }),
            "p.yaml:2: s.l: expected plugin ids without repeats (\"d\" is listed twice), got a list");
}

}  // namespace
}  // namespace ob
