#include "records/results.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"

namespace ob::records {
namespace {

GoalRecord sample() {
  GoalRecord r;
  r.run_id = "crossing/seed_1/layer_on";
  r.scenario = "crossing";
  r.scenario_hash = "0123456789abcdef";
  r.seed = 1;
  r.variant = "layer_on";
  r.clearing_policy = ClearingPolicy::kClear;
  r.mode = RunMode::kClosedLoop;
  r.goal_index = 0;
  r.goal_count = 2;
  r.goal_x = 10;
  r.outcome = Outcome::kSucceeded;
  r.planned_length = 10.5;
  r.driven_length = 11.25;
  r.straight_line = 10.0;
  r.collisions.push_back({12, "rock", 3.5, true});
  r.hidden_rock_contacts = 1;
  r.min_clearance = 0.0;
  r.segmentation.tp[1] = 1000;
  r.segmentation.frames = 4;
  r.segmentation.instances.at(1).ground_truth = 3;
  r.segmentation.instances.at(1).add(0.875F, true);
  r.segmentation.instances.at(1).add(0.25F, false);
  r.sim_time = 20;
  r.wall_time = 0.5;
  r.rtf = 40;
  return r;
}

TEST(Results, JsonRoundTrip) {
  const auto r = sample();
  const auto line = toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto back = fromJsonLine(line, "x:1");
  EXPECT_EQ(toJsonLine(back), line);
  EXPECT_DOUBLE_EQ(back.pathRatio(), 1.125);
  EXPECT_FALSE(back.optimal_length.has_value());
  ASSERT_EQ(back.collisions.size(), 1U);
  EXPECT_TRUE(back.collisions[0].hidden);
}

TEST(Results, InstanceCountsRoundTripAndAnOutOfRangeBinIsNamed) {
  const auto back = fromJsonLine(toJsonLine(sample()), "x:1");
  ASSERT_EQ(back.segmentation.instances.classes.size(), 2U);
  EXPECT_EQ(back.segmentation.instances.classes[0].ground_truth, 0U);
  const ClassDetections& t = back.segmentation.instances.classes[1];
  EXPECT_EQ(t.ground_truth, 3U);
  ASSERT_EQ(t.bins.size(), 2U);
  EXPECT_EQ(t.bins.at(875).tp, 1U);
  EXPECT_EQ(t.bins.at(250).fp, 1U);
  std::string line = toJsonLine(sample());
  const std::string bin = "[875,1,0]";
  ASSERT_NE(line.find(bin), std::string::npos) << line;
  line.replace(line.find(bin), bin.size(), "[1875,1,0]");
  try {
    fromJsonLine(line, "runs.jsonl:3");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "runs.jsonl:3: malformed run record: segmentation.instances: expected bins as [bin, tp, fp] with a "
        "confidence bin in 0..1000, got 1875");
  }
  // A bin without predictions (0/0 precision) or not three numbers is refused too.
  for (const std::string bad : {"[875,0,0]", "[875,1]"}) {
    std::string l = toJsonLine(sample());
    l.replace(l.find(bin), bin.size(), bad);
    try {
      fromJsonLine(l, "runs.jsonl:3");
      FAIL() << bad;
    } catch (const UserError& e) {
      EXPECT_EQ(
          std::string(e.what()).rfind("runs.jsonl:3: malformed run record: segmentation.instances: expected "
                                      "bins as [bin, tp, fp]",
                                      0),
          0U)
          << e.what();
    }
  }
}

TEST(Results, MalformedLineNamesItsPlace) {
  try {
    fromJsonLine("{\"run_id\": 3}", "runs.jsonl:7");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("runs.jsonl:7: malformed run record", 0), 0U) << e.what();
  }
}

TEST(Results, ReadIgnoresACutLastLine) {
  const auto path = std::filesystem::temp_directory_path() / "ob_results_test.jsonl";
  {
    std::ofstream out(path);
    out << toJsonLine(sample()) << "\n" << toJsonLine(sample()).substr(0, 40);
  }
  bool partial = false;
  const auto recs = readRunsJsonl(path.string(), &partial);
  EXPECT_EQ(recs.size(), 1U);
  EXPECT_TRUE(partial);
  std::filesystem::remove(path);
}

TEST(Results, CsvRowHasEveryHeaderColumn) {
  const auto count = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  EXPECT_EQ(count(summaryCsvHeader()), count(summaryCsvRow(sample())));
}

TEST(Results, EnumsRoundTripThroughTheirText) {
  for (const Outcome o : {Outcome::kSucceeded, Outcome::kAborted, Outcome::kError, Outcome::kNotRun})
    EXPECT_EQ(parseOutcome(toString(o)), o) << toString(o);
  for (const RunMode m : {RunMode::kClosedLoop, RunMode::kStatic}) EXPECT_EQ(parseRunMode(toString(m)), m);
  for (const std::string& name : clearingPolicyNames()) {
    const auto p = parseClearingPolicy(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(toString(*p), name);
  }
  EXPECT_EQ(clearingPolicyNames(),
            (std::vector<std::string>{"clear", "reduce", "respect_obstacles", "decay"}));
  EXPECT_FALSE(parseOutcome("Succeeded"));
  EXPECT_FALSE(parseClearingPolicy(""));
}

// A record with the layer off has no clearing policy, an error record of a run that never started
// no mode: both are "" in the file and unset in the record.
TEST(Results, UnsetPolicyAndModeAreEmptyTextAndBack) {
  GoalRecord r = sample();
  r.clearing_policy.reset();
  r.mode.reset();
  r.outcome = Outcome::kError;
  const std::string line = toJsonLine(r);
  EXPECT_NE(line.find("\"clearing_policy\":\"\",\"mode\":\"\""), std::string::npos) << line;
  const GoalRecord back = fromJsonLine(line, "runs.jsonl:1");
  EXPECT_FALSE(back.clearing_policy);
  EXPECT_FALSE(back.mode);
  EXPECT_EQ(back.outcome, Outcome::kError);
}

TEST(Results, AnUnknownOutcomeOrPolicyIsAUserErrorNamingTheLine) {
  std::string line = toJsonLine(sample());
  const auto at = line.find("\"succeeded\"");
  ASSERT_NE(at, std::string::npos);
  std::string bad_outcome = line;
  bad_outcome.replace(at, 11, "\"finished\"");
  std::string bad_policy = line;
  bad_policy.replace(bad_policy.find("\"clear\""), 7, "\"burn\"");
  for (const auto& [text, expected] :
       {std::pair{bad_outcome,
                  "runs.jsonl:3: malformed run record: outcome: expected succeeded, aborted, error or "
                  "not_run, got \"finished\""},
        std::pair{bad_policy,
                  "runs.jsonl:3: malformed run record: clearing_policy: expected clear, reduce, "
                  "respect_obstacles, decay or \"\", got \"burn\""}}) {
    try {
      fromJsonLine(text, "runs.jsonl:3");
      ADD_FAILURE() << "accepted " << text;
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

}  // namespace
}  // namespace ob::records
