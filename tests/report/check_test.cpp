// `orchard-bench check` and `suite --check`: thresholds files and their violations.
#include "report/check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "tests/runner/support/synthetic_results.hpp"
#include "tests/support/helpers.hpp"

namespace ob::report {
namespace {

namespace fs = std::filesystem;
using test::goal;

std::string writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

using test::errorOf;

//! crossing: layer_off aborts 2 of 4, layer_on reaches all; rock_grass: `clear` hits the hidden
//! rock once, `respect` never. Every goal has RTF 40.
std::string checkFolder(const std::string& name) {
  std::vector<records::GoalRecord> recs;
  for (std::uint64_t s = 0; s < 4; ++s) {
    recs.push_back(goal("crossing", s, "layer_off", false, s >= 2, 13.0));
    recs.push_back(goal("crossing", s, "layer_on", true, true, 10.4));
    auto clear = goal("rock_grass", s, "clear", true, true, 10.2);
    if (s == 1) {
      clear.hidden_rock_contacts = 1;
      clear.collisions.push_back({7, "rock", 3.0, true});
    }
    recs.push_back(clear);
    auto respect = goal("rock_grass", s, "respect", true, true, 10.6);
    respect.clearing_policy = records::ClearingPolicy::kRespectObstacles;
    recs.push_back(respect);
  }
  const std::string dir = test::freshDir(name);
  test::FolderOptions o;
  o.artefacts = false;
  test::writeResultFolder(dir, recs, o);
  return dir;
}

const char* kRules = R"(# thresholds for the check tests
checks:
  - metric: aborted_rate
    layer: on
    max: 0.10
  - metric: hidden_rock_contacts
    clearing_policy: respect_obstacles
    max: 0
  - metric: hidden_rock_contacts
    scenario: "rock*"
    variant: clear
    max: 0
  - metric: rtf_min
    min: 30
  - metric: aborted_rate
    layer: off
    max: 0.25
  - metric: path_ratio_median
    scenario: "nothing*"
    max: 2
)";

TEST(Check, EveryViolationInOneLineAndUnmatchedRulesFail) {
  const std::string dir = checkFolder("check_rules");
  const std::string file = writeText(dir + "/thresholds.yaml", kRules);
  const auto t = loadThresholds(file);
  ASSERT_EQ(t.rules.size(), 6U);
  EXPECT_EQ(t.rules[0].where, file + ":3");
  EXPECT_EQ(t.rules[0].layer, std::optional<bool>(true));
  EXPECT_EQ(t.rules[3].boundText(), "rtf_min >= 30");
  const auto out = checkResults(dir, t);
  // 3 layer-on variants + 1 respect + 1 clear + 4 variants + 1 layer off + 1 unmatched rule.
  EXPECT_EQ(out.checks, 11);
  ASSERT_EQ(out.violations.size(), 3U);
  EXPECT_EQ(out.violations[0],
            "FAIL rock_grass / clear: hidden_rock_contacts = 1, expected hidden_rock_contacts <= 0 [" + file +
                ":9]");
  EXPECT_EQ(out.violations[1],
            "FAIL crossing / layer_off: aborted_rate = 0.5, expected aborted_rate <= 0.25 [" + file + ":15]");
  EXPECT_EQ(out.violations[2],
            "FAIL " + file +
                ":18: no scenario / variant matches scenario \"nothing*\", variant \"*\" (check "
                "path_ratio_median <= 2)");
  EXPECT_EQ(out.summaryLine(), "3 of 11 checks failed");
}

TEST(Check, AMetricWithoutAValueIsAViolation) {
  std::vector<records::GoalRecord> recs = {goal("x", 0, "layer_on", true, false)};
  const std::string dir = test::freshDir("check_novalue");
  test::FolderOptions o;
  o.artefacts = false;
  test::writeResultFolder(dir, recs, o);
  const std::string file = writeText(dir + "/t.yaml", "checks:\n  - {metric: path_ratio_median, max: 1.5}\n");
  const auto out = checkResults(dir, loadThresholds(file));
  ASSERT_EQ(out.violations.size(), 1U);
  EXPECT_EQ(out.violations[0],
            "FAIL x / layer_on: path_ratio_median has no value (1 goals, 0 reached, 0 errors); expected "
            "path_ratio_median <= 1.5 [" +
                file + ":2]");
}

TEST(Check, BadThresholdFilesGiveOneLineWithFileLineAndKey) {
  const std::string dir = test::freshDir("check_bad");
  struct Case {
    const char* text;
    std::string expected;  // after "FILE:"
  } cases[] = {
      {"# nothing\nrules: []\n", "2: rules: unknown key (expected one of: checks)"},
      {"{}\n", "1: checks: expected a list of checks (metric, min and/or max, selectors)"},
      {"checks: []\n", "1: checks: expected a non-empty list of checks, got a list"},
      {"checks:\n  - metric: abort_rate\n    max: 0.1\n",
       "2: checks[0].metric: expected one of: goals, errors, success_rate, aborted_rate, path_ratio_median, "
       "path_ratio_max, optimal_ratio_median, optimal_ratio_max, time_to_goal_median, recoveries, "
       "recoveries_per_goal, collisions, goals_with_collision, false_clears, hidden_rock_contacts, "
       "min_clearance, "
       "rtf, rtf_min, seg_precision, seg_recall, got \"abort_rate\""},
      {"checks:\n  - metric: rtf\n", "2: checks[0]: expected `min:`, `max:` or both"},
      {"checks:\n  - metric: rtf\n    min: 50\n    max: 30\n",
       "4: checks[0].max: expected a value >= min (50), got \"30\""},
      {"checks:\n  - metric: rtf\n    maximum: 30\n",
       "3: checks[0].maximum: unknown key (expected one of: clearing_policy, layer, max, metric, min, "
       "scenario, "
       "variant)"},
      {"checks:\n  - metric: rtf\n    min: 30\ndefaults: {}\n",
       "4: defaults: unknown key (expected one of: checks)"},
      {"checks:\n  - metric: rtf\n    clearing_policy: respekt\n    min: 1\n",
       "3: checks[0].clearing_policy: expected one of: clear, reduce, respect_obstacles, decay, got "
       "\"respekt\""},
      {"checks:\n  - metric: rtf\n    layer: maybe\n    min: 1\n", "3: checks[0].layer: expected "},
      {"checks:\n  - metric: rtf\n    min: fast\n", "3: checks[0].min: expected "},
      {"checks:\n  - rtf\n", "2: checks[0]: expected a mapping, got \"rtf\""},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string file = writeText(dir + "/bad" + std::to_string(i++) + ".yaml", c.text);
    const std::string err = errorOf([&] { loadThresholds(file); });
    EXPECT_EQ(err.rfind(file + ":" + c.expected, 0), 0U)
        << "input:\n"
        << c.text << "got:      " << err << "\nexpected: " << file << ":" << c.expected;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
  EXPECT_EQ(errorOf([&] { loadThresholds(dir + "/absent.yaml"); }).rfind(dir + "/absent.yaml", 0), 0U);
}

TEST(Check, CommandLineExitCodes) {
  const std::string dir = checkFolder("check_cli");
  const std::string cli = OB_CLI;
  const std::string pass = writeText(
      dir + "/pass.yaml", "checks:\n  - {metric: rtf_min, min: 30}\n  - {metric: errors, max: 0}\n");
  auto r = test::runCommand(cli + " check " + dir + " " + pass);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "check: all 8 checks passed (2 rules in " + pass + ")\n");

  const std::string fail = writeText(dir + "/fail.yaml", kRules);
  r = test::runCommand(cli + " check " + dir + " " + fail);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4) << r.out;  // 3 violations + summary
  EXPECT_NE(r.out.find("check: 3 of 11 checks failed (6 rules in " + fail + ")\n"), std::string::npos)
      << r.out;

  const std::string bad = writeText(dir + "/bad.yaml", "checks:\n  - metric: rtf\n");
  r = test::runCommand(cli + " check " + dir + " " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: " + bad + ":2: checks[0]: expected `min:`, `max:` or both\n");

  // suite --check reads the thresholds before anything runs: a bad file costs nothing.
  const std::string out = dir + "/suite_out";
  r = test::runCommand(cli + " suite tests/runner/fixtures/suite_a --out " + out + " --check " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "orchard-bench: error: " + bad + ":2: checks[0]: expected `min:`, `max:` or both\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Check, TheCiThresholdsFileIsValid) {
  const auto t = loadThresholds("scenarios/thresholds/ci.yaml");
  EXPECT_GE(t.rules.size(), 4U);
}

}  // namespace
}  // namespace ob::report
