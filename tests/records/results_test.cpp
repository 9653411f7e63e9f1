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
  r.clearing_policy = "clear";
  r.mode = "closed_loop";
  r.goal_index = 0;
  r.goal_count = 2;
  r.goal_x = 10;
  r.outcome = "succeeded";
  r.planned_length = 10.5;
  r.driven_length = 11.25;
  r.straight_line = 10.0;
  r.collisions.push_back({12, "rock", 3.5, true});
  r.hidden_rock_contacts = 1;
  r.min_clearance = 0.0;
  r.segmentation.tp[1] = 1000;
  r.segmentation.frames = 4;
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

}  // namespace
}  // namespace ob::records
