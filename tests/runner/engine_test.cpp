// The closed loop end to end, on small scenarios (tests/runner/fixtures/engine/): the direction of
// the layer's effect (measured, never a hard-coded number), the hidden-rock risk and the policy
// that avoids it, the static mode, lazy vs eager rendering, determinism across --jobs, resume
// after a killed suite, and bad scenario files.
#include "runner/engine.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "common/error.hpp"
#include "records/results.hpp"
#include "records/run_folder.hpp"
#include "tests/support/helpers.hpp"

namespace ob::runner {
namespace {

namespace fs = std::filesystem;
const std::string kDir = "tests/runner/fixtures/engine/";

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ob_engine_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

records::GoalRecord runOne(const std::string& file, const std::string& variant, std::uint64_t seed,
                           bool eager = false, std::string* out_dir = nullptr) {
  const Scenario s = Scenario::load(file);
  RunRequest req;
  req.scenario = &s;
  req.seed = seed;
  req.variant = &s.variant(variant);
  req.out_dir =
      freshDir(s.name() + "_" + variant + "_" + std::to_string(seed) + (eager ? "_eager" : "")).string();
  req.eager_sensors = eager;
  if (out_dir) *out_dir = req.out_dir;
  const auto records = executeRun(req);
  EXPECT_EQ(records.size(), 1U);
  EXPECT_TRUE(fs::exists(fs::path(req.out_dir) / "records.jsonl"));
  return records.front();
}

std::string describe(const records::GoalRecord& r) {
  return r.variant + ": " + records::toString(r.outcome) +
         (r.abort_reason.empty() ? "" : " (" + r.abort_reason + ")") + ", driven " +
         std::to_string(r.driven_length) + " m of " + std::to_string(r.straight_line) + " m straight, " +
         std::to_string(r.collisions.size()) + " collisions";
}

//! Every field but the machine-dependent ones (wall_time, rtf) and the run id.
std::string deterministicPart(records::GoalRecord r) {
  r.wall_time = 0;
  r.rtf = 0;
  return records::toJsonLine(r);
}

TEST(Engine, TheLayerLetsTheRobotThroughTheGrassItOtherwiseAvoids) {
  const records::GoalRecord off = runOne(kDir + "tiny_grass.yaml", "layer_off", 1);
  const records::GoalRecord on = runOne(kDir + "tiny_grass.yaml", "layer_on", 1);
  ASSERT_EQ(on.outcome, records::Outcome::kSucceeded) << describe(on);
  // The direction the paper claims: without the layer the goal is aborted or reached by a detour.
  EXPECT_TRUE(off.outcome == records::Outcome::kAborted || off.driven_length > 1.1 * on.driven_length)
      << describe(off) << " | " << describe(on);
  EXPECT_LT(on.driven_length, 1.1 * on.straight_line) << describe(on);
  EXPECT_TRUE(on.collisions.empty()) << describe(on);
  EXPECT_EQ(off.false_clears, 0);  // nothing clears with the layer off
  EXPECT_GT(on.segmentation.frames, 0U);
  EXPECT_GT(on.segmentation.tp[1], 0U);
  // Instance level against the annotation of the same frames: the oracle's traversable components
  // are the annotation's vegetation regions one for one (pixel-exact classes, same closing).
  ASSERT_EQ(on.segmentation.instances.classes.size(), 2U);
  const ClassDetections& trav = on.segmentation.instances.classes[1];
  EXPECT_GT(trav.ground_truth, 0U);
  std::uint64_t tp = 0, fp = 0;
  for (const auto& [bin, b] : trav.bins) {
    tp += b.tp;
    fp += b.fp;
  }
  EXPECT_EQ(tp, trav.ground_truth) << records::toJsonLine(on);
  EXPECT_EQ(fp, 0U) << records::toJsonLine(on);
  ASSERT_TRUE(on.optimal_length.has_value());
  EXPECT_NEAR(*on.optimal_length, on.straight_line, 0.5);  // the ground truth has no SOLID here
}

TEST(Engine, HiddenRockIsHitWithClearAndAvoidedWithRespectObstacles) {
  // scenarios/default/rock_in_grass.yaml: a 0.45 m rock in a sparse 0.55 m sward, taller than the
  // LiDAR plane (the LiDAR marks it) and lower than the grass (flagged hidden).
  const std::string file = "scenarios/default/rock_in_grass.yaml";
  const records::GoalRecord clear = runOne(file, "layer_on", 1);
  const records::GoalRecord respect = runOne(file, "respect", 1);
  EXPECT_GT(clear.hidden_rock_contacts, 0) << describe(clear);
  EXPECT_GT(clear.false_clears, 0) << describe(clear);
  EXPECT_EQ(respect.hidden_rock_contacts, 0) << describe(respect);
  EXPECT_TRUE(respect.collisions.empty()) << describe(respect);
  // Avoided means driven around, not stopped in front of it: with seed 1 the robot gets past the
  // rock to the goal. (Seed 0 is the benchmark's other outcome: boxed in by the rock's marks and
  // the grass beside it, the navigator aborts with collision_ahead 1 m short of the rock; the
  // suite reports it as an abort, not as a success.)
  EXPECT_EQ(respect.outcome, records::Outcome::kSucceeded) << describe(respect);
  EXPECT_GT(respect.driven_length, 0.95 * respect.straight_line) << describe(respect);
}

TEST(Engine, StaticModePlansOnceOnTheCostmapTheSensorsBuilt) {
  const records::GoalRecord off = runOne(kDir + "static_grass.yaml", "layer_off", 1);
  std::string on_dir;
  const records::GoalRecord on = runOne(kDir + "static_grass.yaml", "layer_on", 1, false, &on_dir);
  EXPECT_EQ(on.mode, records::RunMode::kStatic);
  // Its one plan is logged as the navigator logs plans (one events writer for both modes).
  std::ifstream events(fs::path(on_dir) / "events.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(events, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0].value("event", ""), "plan_succeeded") << lines[0].dump();
  EXPECT_EQ(lines[0].value("goal_index", -1), 0);
  EXPECT_EQ(lines[0].value("path_length", 0.0), on.planned_length.value_or(-1.0)) << lines[0].dump();
  EXPECT_EQ(on.driven_length, 0.0);
  ASSERT_TRUE(on.planned_length.has_value()) << describe(on);
  // Without the layer the plan goes round the grass the LiDAR saw (or fails); with it, through.
  EXPECT_TRUE(!off.planned_length || *off.planned_length > *on.planned_length + 0.5)
      << (off.planned_length ? std::to_string(*off.planned_length) : "no plan") << " vs "
      << *on.planned_length;
}

TEST(Engine, LazySensorsGiveTheNumbersOfRenderingAndCastingEverything) {
  const records::GoalRecord lazy = runOne(kDir + "tiny_grass.yaml", "layer_on", 1, false);
  const records::GoalRecord eager = runOne(kDir + "tiny_grass.yaml", "layer_on", 1, true);
  EXPECT_EQ(deterministicPart(lazy), deterministicPart(eager));
}

TEST(Engine, TheRobotNavigatesOnItsEstimatedFramesAndTheirErrorIsMeasured) {
  // Perfect localisation ignores the odometry: the numbers of tiny_grass, drift or not.
  const records::GoalRecord plain = runOne(kDir + "tiny_grass.yaml", "layer_on", 1);
  const records::GoalRecord perfect = runOne(kDir + "tiny_drift.yaml", "perfect", 1);
  EXPECT_EQ(perfect.localisation.mode, "perfect");
  EXPECT_EQ(perfect.localisation.max_xy, 0.0);
  EXPECT_EQ(perfect.driven_length, plain.driven_length);
  EXPECT_EQ(perfect.time_to_goal, plain.time_to_goal);
  EXPECT_EQ(perfect.false_clears, plain.false_clears);
  EXPECT_DOUBLE_EQ(perfect.localisation.lost_threshold, 0.7) << "the global costmap's inflation_radius";

  // The odometry alone drifts, and the slip in the grass adds to it; the robot drives on it.
  std::string odo_dir;
  const records::GoalRecord odo = runOne(kDir + "tiny_drift.yaml", "odometry", 1, false, &odo_dir);
  EXPECT_EQ(odo.localisation.mode, "odometry");
  EXPECT_GT(odo.localisation.max_xy, 0.1) << describe(odo);
  EXPECT_GT(odo.localisation.mean_xy, 0.0);
  EXPECT_LE(odo.localisation.mean_xy, odo.localisation.max_xy);
  EXPECT_GT(odo.localisation.max_yaw, 0.0);
  EXPECT_NE(odo.driven_length, perfect.driven_length);
  // trajectory.csv carries the estimate beside the truth; the last row's error is the distance.
  const std::string traj = test::slurp((fs::path(odo_dir) / "trajectory.csv").string());
  EXPECT_EQ(traj.substr(0, traj.find('\n')), "t,x,y,yaw,goal_index,est_x,est_y,est_yaw,loc_error");
  double last_error = -1.0, max_error = 0.0;
  std::istringstream rows(traj.substr(traj.find('\n') + 1));
  for (std::string row; std::getline(rows, row);) {
    double v[9];
    char comma = 0;
    std::istringstream in(row);
    in >> v[0];
    for (int i = 1; i < 9; ++i) in >> comma >> v[i];
    ASSERT_TRUE(in) << row;
    EXPECT_NEAR(v[8], std::hypot(v[5] - v[1], v[6] - v[2]), 1e-6) << row;  // 9 significant digits
    last_error = v[8];
    max_error = std::max(max_error, v[8]);
  }
  EXPECT_GT(last_error, 0.0);
  EXPECT_NEAR(max_error, odo.localisation.max_xy, 1e-8);

  // A 10 Hz localiser with 1 cm noise keeps the error at the cm level.
  const records::GoalRecord corr = runOne(kDir + "tiny_drift.yaml", "corrected", 1);
  EXPECT_EQ(corr.localisation.mode, "corrected");
  EXPECT_GT(corr.localisation.max_xy, 0.0);
  EXPECT_LT(corr.localisation.max_xy, 0.1) << describe(corr);
  EXPECT_LT(corr.localisation.max_xy, odo.localisation.max_xy);
  EXPECT_EQ(corr.outcome, records::Outcome::kSucceeded) << describe(corr);
  EXPECT_EQ(deterministicPart(corr), deterministicPart(runOne(kDir + "tiny_drift.yaml", "corrected", 1)));
}

TEST(Engine, AGoalInsideASolidObjectIsRefusedBeforeTheRunAsAStartIs) {
  // A crate stands on the goal: no plan can end there, so the run would only burn its timeout.
  const Scenario s = Scenario::load(kDir + "bad/goal_in_solid.yaml");
  RunRequest req;
  req.scenario = &s;
  req.seed = 1;
  req.variant = &s.variant("layer_on");
  req.out_dir = freshDir("goal_in_solid").string();
  try {
    executeRun(req);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), kDir +
                                         "bad/goal_in_solid.yaml:6: goals[0]: expected a goal clear of SOLID "
                                         "objects, got (13.000000, 4.500000) inside crate 3 (seed 1)");
  }
  EXPECT_FALSE(fs::exists(req.out_dir)) << "nothing is written";
}

TEST(Engine, RunFolderHoldsTheResultContract) {
  const Scenario s = Scenario::load(kDir + "tiny_grass.yaml");
  RunRequest req;
  req.scenario = &s;
  req.seed = 1;
  req.variant = &s.variant("layer_on");
  req.out_dir = freshDir("contract").string();
  executeRun(req);
  for (const char* f :
       {"scenario.yaml", "nav2_params.yaml", "records.jsonl", "events.jsonl", "trajectory.csv", "plan.csv",
        "topdown.png", "topdown.json", "costmap_local.png", "costmap_local.json", "costmap_global.png",
        "costmap_global.json", "perception.json", "topdown_path.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(req.out_dir) / f)) << f;
  }
  const std::string resolved = test::slurp((fs::path(req.out_dir) / "scenario.yaml").string());
  const YAML::Node doc = YAML::Load(resolved);
  ASSERT_TRUE(doc["seeds"] && doc["seeds"].IsSequence()) << resolved;
  EXPECT_EQ(doc["seeds"].size(), 1U);
  EXPECT_EQ(doc["seeds"][0].as<int>(), 1);
  EXPECT_EQ(doc["variants"][0]["name"].as<std::string>(), "layer_on");
  EXPECT_TRUE(fs::path(doc["costmap"].as<std::string>()).is_absolute()) << "runs again from anywhere";
  EXPECT_NE(resolved.find("tiny_grass"), std::string::npos);
  // The resolved params carry the variant's switch.
  const std::string params = test::slurp((fs::path(req.out_dir) / "nav2_params.yaml").string());
  EXPECT_NE(params.find("orchard_bench::TraversabilityLayer"), std::string::npos);
  const std::string trajectory = test::slurp((fs::path(req.out_dir) / "trajectory.csv").string());
  EXPECT_EQ(trajectory.rfind("t,x,y,yaw,goal_index,est_x,est_y,est_yaw,loc_error\n", 0), 0U);
  // The costmap moments: both costmaps at 0, 5, 10, ... s up to the run's end, and its index.
  const fs::path index = fs::path(req.out_dir) / records::kMomentIndex;
  ASSERT_TRUE(fs::exists(index));
  const auto m = records::parseMomentsJson(test::slurp(index.string()), index.string());
  ASSERT_GE(m.times.size(), 2U);
  for (std::size_t i = 0; i < m.times.size(); ++i) {
    EXPECT_EQ(m.times[i], records::kMomentPeriod * static_cast<double>(i));
    for (const char* which : {"local", "global"}) {
      const fs::path png = fs::path(req.out_dir) / records::momentPngPath(which, m.times[i]);
      EXPECT_TRUE(fs::exists(png)) << png;
      EXPECT_TRUE(fs::exists(records::geometryPathOf(png.string()))) << png;
    }
  }
  double end = 0.0;
  for (const auto& r : records::readRunsJsonl((fs::path(req.out_dir) / "records.jsonl").string()))
    end += r.sim_time;
  EXPECT_LE(m.times.back(), end + 1.0);
  EXPECT_GT(m.times.back() + records::kMomentPeriod, end - 1.0) << "a moment every 5 s up to the end";
}

// --- Through the CLI ----------------------------------------------------------------------------

std::map<std::string, std::string> deterministicRecords(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& r : records::readRunsJsonl((dir / "runs.jsonl").string())) {
    const auto key = r.run_id + "#" + std::to_string(r.goal_index);
    EXPECT_EQ(out.count(key), 0U) << "duplicate record " << key;
    out[key] = deterministicPart(r);
  }
  return out;
}

TEST(EngineCli, SameNumbersWhateverJobs) {
  const fs::path a = freshDir("jobs1"), b = freshDir("jobs2");
  const auto r1 =
      test::runCommand(std::string(OB_CLI) + " suite " + kDir + "suite --out " + a.string() + " --jobs 1 -q");
  ASSERT_EQ(r1.exit_code, 0) << r1.out << r1.err;
  const auto r2 =
      test::runCommand(std::string(OB_CLI) + " suite " + kDir + "suite --out " + b.string() + " --jobs 2 -q");
  ASSERT_EQ(r2.exit_code, 0) << r2.out << r2.err;
  const auto ra = deterministicRecords(a), rb = deterministicRecords(b);
  EXPECT_EQ(ra.size(), 4U);
  EXPECT_EQ(ra, rb);
}

TEST(EngineCli, ResumeAfterAKilledSuiteLosesNoFinishedRun) {
  const fs::path dir = freshDir("resume"), whole = freshDir("resume_whole");
  const std::string suite = std::string(OB_CLI) + " suite " + kDir + "suite --jobs 1 -q --out ";
  // Kill -9 the suite once its first run is recorded (its running child dies with it).
  const auto killed = test::runCommand("(" + suite + dir.string() +
                                       " & pid=$!; for i in $(seq 600); do "
                                       "[ -s " +
                                       (dir / "runs.jsonl").string() +
                                       " ] && break; sleep 0.1; done; "
                                       "kill -9 $pid; wait $pid) ; true");
  ASSERT_TRUE(fs::exists(dir / "runs.jsonl")) << killed.err;
  const std::size_t before = records::readRunsJsonl((dir / "runs.jsonl").string()).size();
  ASSERT_GE(before, 1U);
  ASSERT_LT(before, 4U) << "the suite finished before it could be killed";
  // Without --resume the folder is refused; with it the rest runs.
  const auto refused = test::runCommand(suite + dir.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  const auto resumed = test::runCommand(suite + dir.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  const auto full = test::runCommand(suite + whole.string());
  ASSERT_EQ(full.exit_code, 0) << full.err;
  EXPECT_EQ(deterministicRecords(dir), deterministicRecords(whole));
}

TEST(EngineCli, TerminatedBeforeTheFirstRunEndsMarksEveryRunNotRun) {
  // SIGTERM as soon as the output folder exists (the poll does not sleep, so this lands before
  // the first run starts, as often as not): no runs.jsonl yet, and none is needed to say what
  // did not run. The suite holds its signal handlers from before it makes the folder; when it
  // installed them only once the pool started, this was the default action's exit 143 nearly
  // every time.
  const fs::path dir = freshDir("sigterm_first");
  const std::string suite =
      std::string(OB_CLI) + " suite " + kDir + "suite --jobs 1 -q --out " + dir.string();
  const auto r = test::runCommand("(" + suite + " & pid=$!; i=0; until [ -d " + (dir / "runs").string() +
                                  " ] || [ $i -ge 10000000 ]; do i=$((i+1)); done; kill -TERM $pid; "
                                  "wait $pid; echo rc=$?)");
  ASSERT_FALSE(fs::exists(dir / "runs.jsonl")) << "the first run finished before the signal";
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(r.err.find("cannot open"), std::string::npos) << r.err;
  const std::string summary = test::slurp((dir / "summary.csv").string());
  EXPECT_NE(summary.find("not_run"), std::string::npos) << summary;
  const auto resumed = test::runCommand(suite + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(deterministicRecords(dir).size(), 4U);
}

TEST(EngineCli, InterruptStopsCleanlyAndMarksTheRestNotRun) {
  const fs::path dir = freshDir("sigint");
  const std::string suite =
      std::string(OB_CLI) + " suite " + kDir + "suite --jobs 1 -q --out " + dir.string();
  const auto r = test::runCommand("(" + suite + " & pid=$!; for i in $(seq 600); do [ -s " +
                                  (dir / "runs.jsonl").string() +
                                  " ] && break; sleep 0.1; done; kill -INT $pid; "
                                  "wait $pid; echo rc=$?)");
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
  const std::string summary = test::slurp((dir / "summary.csv").string());
  EXPECT_NE(summary.find("not_run"), std::string::npos) << summary;
  // The line it prints is the command to run next, as the parsed options reproduce it (a flag
  // as its name, not "--quiet true").
  const std::string hint = "continue with: orchard-bench ";
  const auto at = r.out.find(hint);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string rest = r.out.substr(at + hint.size(), r.out.find('\n', at) - at - hint.size());
  EXPECT_NE(rest.find(" --quiet"), std::string::npos) << rest;
  EXPECT_EQ(rest.find(" true"), std::string::npos) << rest;
  const auto resumed = test::runCommand(std::string(OB_CLI) + " " + rest);
  ASSERT_EQ(resumed.exit_code, 0) << rest << "\n" << resumed.err;
  EXPECT_EQ(deterministicRecords(dir).size(), 4U);
  EXPECT_EQ(test::slurp((dir / "summary.csv").string()).find("not_run"), std::string::npos);
}

TEST(EngineCli, BadScenarioFilesGiveOneLineExitTwoAndWriteNothing) {
  struct Case {
    const char* file;
    const char* expected;  // the whole stderr line after "orchard-bench: error: "
  } cases[] = {
      {"unknown_section.yaml",
       "bad/unknown_section.yaml:2: planer: unknown scenario section (expected one of: include, name, "
       "description, "
       "mode, seeds, world, sensors, localisation, pipeline, costmap, planner, navigator, goals, variants, "
       "static, limits, "
       "map)"},
      {"missing_params.yaml", "bad/missing_params.yaml:2: costmap: no such Nav2 params file "},
      {"world_key.yaml",
       "bad/world_key.yaml:4: world.patches[0].kind: expected one of: grass, weeds, bush, got \"moss\""},
      {"goal_off_ground.yaml",
       "bad/goal_off_ground.yaml:3: goals[0]: expected a goal on the ground rectangle, got (30.000000, "
       "4.500000)"},
      {"control_period.yaml",
       "bad/control_period.yaml:2: limits.control_period: expected a whole number of robot steps "
       "(world.robot.step = 0.01 s), got \"0.055\""},
      {"planner_plugin.yaml",
       "bad/planner_plugin.yaml:2: planner_server.ros__parameters.GridBased.plugin: expected "},
      {"segmenter.yaml",
       "bad/segmenter.yaml:2: perception.ros__parameters.segmenter: expected one of: oracle, forest, "
       "yolov8-onnx, external, got \"yolov9\""},
      {"external_command.yaml",
       "bad/external_command.yaml:6: perception.ros__parameters.external.command: expected an executable "
       "file at "},
      {"external_model.yaml",
       "bad/external_model.yaml:7: perception.ros__parameters.external.model_files: expected a regular file "
       "at "},
      {"no_layer.yaml", "bad/no_layer.yaml:3: no orchard_bench::TraversabilityLayer in the plugins of "},
      // Issue 15, class 1: every mapping's keys are checked; the project's sections with a hint,
      // Nav2's sections by Nav2's rule (a misspelling of a modelled key is an error).
      {"oracle_typo.yaml",
       "bad/oracle_typo.yaml:4: perception.ros__parameters.oracle.mis_rate: unknown key, did you mean "
       "`miss_rate`?"},
      {"navigator_typo.yaml",
       "bad/navigator_typo.yaml:5: controller_server.ros__parameters.general_goal_checker.xy_goal_tolerence: "
       "unknown key, did you mean `xy_goal_tolerance`?"},
      {"navigator_section.yaml",
       "bad/navigator_section.yaml:3: navigator.controler_server: unknown key, did you mean "
       "`controller_server`?"},
      {"controller_type.yaml",
       "bad/controller_type.yaml:5: controller_server.ros__parameters.FollowPath.plugin: expected one of: "
       "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController (the types implemented here), "
       "got \"nav2_mppi_controller::MPPIController\""},
      {"traverse_one_row.yaml",
       "bad/traverse_one_row.yaml:5: goals.traverse_rows: traverse_rows needs world.rows.count >= 2"},
  };
  for (const auto& c : cases) {
    for (const std::string form : {"--variant layer_on", ""}) {
      const fs::path out = freshDir(std::string("bad_") + c.file);
      const auto r = test::runCommand(std::string(OB_CLI) + " run " + kDir + "bad/" + c.file + " " + form +
                                      " --out " + out.string());
      EXPECT_EQ(r.exit_code, 2) << c.file << ": " << r.err;
      const std::string prefix = "orchard-bench: error: " + kDir + c.expected;
      EXPECT_EQ(r.err.rfind(prefix, 0), 0U)
          << c.file << "\n  got:      " << r.err << "  expected: " << prefix;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.file << ": " << r.err;
      EXPECT_FALSE(fs::exists(out)) << c.file << ": something was written";
    }
  }
}

// --- The user's own segmenter as a process (segmenter: external) -------------------------------

//! A scenario file in `dir` on the tiny crossing whose segmenter is `command` (YAML flow list).
std::string externalScenario(const fs::path& dir, const std::string& name, const std::string& command,
                             const std::string& extra = "") {
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "include: " << fs::absolute(kDir + "tiny_grass.yaml").string() << "\n"
                      << "name: " << name << "\n"
                      << "pipeline:\n  segmenter: external\n  external:\n    command: " << command << "\n"
                      << extra;
  return file.string();
}

bool debianPythonHasNumpy() { return test::runCommand("/usr/bin/python3 -c 'import numpy'").exit_code == 0; }

const std::string kNumpyClient =
    "[/usr/bin/python3, " + fs::absolute("tools/segmenters/numpy_segmenter.py").string() + "]";

TEST(EngineCli, TheNumpySegmenterProcessGivesTheSameNumbersWhateverJobs) {
  if (!debianPythonHasNumpy()) GTEST_SKIP() << "/usr/bin/python3 without NumPy (Debian: python3-numpy)";
  const fs::path suite = freshDir("ext_suite");
  externalScenario(suite, "tiny_numpy", kNumpyClient,
                   "    send_depth: true\n    latency: 0.0329\n    model_files: [" +
                       fs::absolute("tools/segmenters/numpy_segmenter.py").string() + "]\nseeds: [1, 2]\n");
  const fs::path a = freshDir("ext_jobs1"), b = freshDir("ext_jobs2");
  const auto r1 = test::runCommand(std::string(OB_CLI) + " suite " + suite.string() + " --out " + a.string() +
                                   " --jobs 1 -q");
  ASSERT_EQ(r1.exit_code, 0) << r1.out << r1.err;
  const auto r2 = test::runCommand(std::string(OB_CLI) + " suite " + suite.string() + " --out " + b.string() +
                                   " --jobs 2 -q");
  ASSERT_EQ(r2.exit_code, 0) << r2.out << r2.err;
  const auto ra = deterministicRecords(a);
  EXPECT_EQ(ra.size(), 4U);  // 2 seeds x the layer on / off
  EXPECT_EQ(ra, deterministicRecords(b));
  // The run says which segmenter it was (its files' SHA-256) and what it cost per frame.
  const auto pj =
      nlohmann::json::parse(test::slurp((a / "runs/tiny_numpy/seed_1/layer_on/perception.json").string()));
  EXPECT_EQ(pj.at("segmenter"), "external");
  EXPECT_NE(pj.at("segmenter_identity").get<std::string>().find("numpy_segmenter.py sha256:"),
            std::string::npos);
  EXPECT_GT(pj.at("segmented").get<int>(), 0);
  EXPECT_EQ(pj.at("external").at("frames"), pj.at("segmented"));
  EXPECT_DOUBLE_EQ(pj.at("external").at("latency_s").get<double>(), 0.0329);
  EXPECT_EQ(pj.at("external").at("child_name"), "numpy-colour-depth");
}

TEST(EngineCli, ResumeRefusesResultsOfAnotherModelFile) {
  const fs::path suite = freshDir("ext_model_suite"), out = freshDir("ext_model_out");
  const fs::path model = suite / "weights.bin";
  fs::create_directories(suite);
  std::ofstream(model) << "weights v1";
  externalScenario(suite, "tiny_peer", "[" + std::string(OB_SEGMENTER_PEER) + ", --mode, ok-instances]",
                   "    model_files: [weights.bin]\nvariants:\n  - {name: layer_on, layer: on}\n");
  const std::string cmd =
      std::string(OB_CLI) + " suite " + suite.string() + " --jobs 1 -q --out " + out.string();
  const auto first = test::runCommand(cmd);
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  const auto manifest = nlohmann::json::parse(test::slurp((out / "suite.json").string()));
  EXPECT_NE(
      manifest.at("scenarios").at(0).at("segmenters").at(0).get<std::string>().find("weights.bin sha256:"),
      std::string::npos)
      << manifest.dump();
  // The same files: --resume has nothing to do. Another model file: refused, nothing run.
  EXPECT_EQ(test::runCommand(cmd + " --resume").exit_code, 0);
  std::ofstream(model) << "weights v2";
  const auto refused = test::runCommand(cmd + " --resume");
  EXPECT_EQ(refused.exit_code, 2) << refused.out << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_NE(refused.err.find("segmenter model files"), std::string::npos) << refused.err;
}

TEST(EngineCli, AFailingSegmenterProcessIsAnErrorRecordAndTheSuiteGoesOn) {
  const fs::path suite = freshDir("ext_fail_suite"), out = freshDir("ext_fail_out");
  externalScenario(suite, "tiny_dies",
                   "[" + std::string(OB_SEGMENTER_PEER) + ", --mode, exit-after, --frames, 2]",
                   "variants:\n  - {name: layer_on, layer: on}\n");
  externalScenario(suite, "tiny_fine", "[" + std::string(OB_SEGMENTER_PEER) + ", --mode, ok-instances]",
                   "variants:\n  - {name: layer_on, layer: on}\n");
  const auto r = test::runCommand(std::string(OB_CLI) + " suite " + suite.string() + " --jobs 2 -q --out " +
                                  out.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // ran, with an error record
  const auto recs = records::readRunsJsonl((out / "runs.jsonl").string());
  ASSERT_EQ(recs.size(), 2U);
  for (const auto& rec : recs) {
    if (rec.scenario == "tiny_fine") {
      EXPECT_NE(rec.outcome, records::Outcome::kError) << rec.error;
      continue;
    }
    EXPECT_EQ(rec.outcome, records::Outcome::kError);
    // The segmenter, what happened, and its last stderr line, in one line.
    EXPECT_NE(rec.error.find("external segmenter '" + std::string(OB_SEGMENTER_PEER) + " --mode exit-after"),
              std::string::npos)
        << rec.error;
    EXPECT_NE(rec.error.find("while the harness waited for RESULT of frame 2"), std::string::npos)
        << rec.error;
    EXPECT_NE(rec.error.find("segmenter_peer: giving up after 2 frames"), std::string::npos) << rec.error;
  }
  // The run's own exit code says "the run failed", not "internal error".
  const auto one = test::runCommand(std::string(OB_CLI) + " run " + (suite / "tiny_dies.yaml").string() +
                                    " --variant layer_on --out " + freshDir("ext_fail_run").string());
  EXPECT_EQ(one.exit_code, 4) << one.err;
  EXPECT_EQ(one.err.find("internal error"), std::string::npos) << one.err;
}

TEST(EngineCli, AnErrorRecordTheSuiteWritesSaysWhichLayerTheRunHad) {
  // The record of a run that died is written by the suite, not the run: it must still say
  // layer off for a layer_off run (issue 15 found `layer: on` there).
  const fs::path suite = freshDir("ext_fail_layer_suite"), out = freshDir("ext_fail_layer_out");
  externalScenario(suite, "tiny_dies_off",
                   "[" + std::string(OB_SEGMENTER_PEER) + ", --mode, exit-after, --frames, 2]",
                   "variants:\n  - {name: layer_off, layer: off}\n  - {name: respect, layer: on, "
                   "clearing_policy: respect_obstacles}\n");
  const auto r = test::runCommand(std::string(OB_CLI) + " suite " + suite.string() + " --jobs 2 -q --out " +
                                  out.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto recs = records::readRunsJsonl((out / "runs.jsonl").string());
  ASSERT_EQ(recs.size(), 2U);
  for (const auto& rec : recs) {
    EXPECT_EQ(rec.outcome, records::Outcome::kError) << rec.run_id;
    if (rec.variant == "layer_off") {
      EXPECT_FALSE(rec.layer);
      EXPECT_FALSE(rec.clearing_policy.has_value());
    } else {
      EXPECT_TRUE(rec.layer);
      ASSERT_TRUE(rec.clearing_policy.has_value());
      EXPECT_EQ(*rec.clearing_policy, records::ClearingPolicy::kRespectObstacles);
    }
  }
}

}  // namespace
}  // namespace ob::runner
