// Fakes the result folders `orchard-bench suite` writes, and the run folders inside them, with
// made-up numbers (see synthetic_results.hpp); file names, image geometry and CSV headers come
// from records/run_folder.hpp, as the engine's do.
#include "tests/runner/support/synthetic_results.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "common/random.hpp"
#include "msgs/geometry.hpp"
#include "navigation/nav_events.hpp"
#include "pipeline/costmap/cost_values.hpp"
#include "records/run_folder.hpp"
#include "runner/scenario.hpp"
#include "runner/suite.hpp"

namespace ob::test {
namespace fs = std::filesystem;
using navigation::NavEventType;
using records::GoalRecord;
using Point = std::pair<double, double>;

namespace {

constexpr double kSpeed = 0.45;           // [m/s] mean speed of the made-up robot
constexpr double kInscribed = 0.345;      // [m] padded Husky half width (nav2-semantics.md)
constexpr double kInflationRadius = 0.7;  // [m] nav2_bringup local costmap
constexpr double kCostScaling = 3.0;

//! Test data needs no crash safety: a plain write, without writeFileAtomic's fsync (which would
//! make the folders of a test take seconds).
void writeFile(const std::string& path, const std::string& content) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

double uniform(Rng& rng, double lo, double hi) {
  // Not std::uniform_real_distribution: its algorithm differs between standard libraries.
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

//! A path from a to b that bows sideways by `h` [m] (half a sine period), sampled every ~0.1 m.
std::vector<Point> bowedPath(Point a, Point b, double h) {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double d = std::hypot(dx, dy);
  const int n = std::max(2, static_cast<int>(d / 0.1));
  std::vector<Point> out;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double off = h * std::sin(M_PI * t);
    out.emplace_back(a.first + dx * t - dy / d * off, a.second + dy * t + dx / d * off);
  }
  return out;
}

double lengthOf(const std::vector<Point>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].first - p[i - 1].first, p[i].second - p[i - 1].second);
  return l;
}

//! A bowed path from a to b whose length is `length` (>= |ab|), found by bisection on the bow.
std::vector<Point> pathOfLength(Point a, Point b, double length) {
  double lo = 0, hi = std::max(1.0, length);
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (lengthOf(bowedPath(a, b, mid)) < length ? lo : hi) = mid;
  }
  return bowedPath(a, b, lo);
}

//! The first `length` metres of a path.
std::vector<Point> truncated(const std::vector<Point>& p, double length) {
  std::vector<Point> out;
  double l = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i > 0) l += std::hypot(p[i].first - p[i - 1].first, p[i].second - p[i - 1].second);
    if (l > length) break;
    out.push_back(p[i]);
  }
  return out;
}

//! Around the grass patch through the corridor above it, corners rounded (Chaikin), ~0.1 m steps.
std::vector<Point> detourPath(const SyntheticWorld& w, Point a, Point b) {
  const double yc = 0.5 * (w.grass[3] + (w.height - 1.0 - 0.35));
  std::vector<Point> p = {a, {w.grass[0] - 1.2, yc}, {w.grass[2] + 1.2, yc}, b};
  for (int k = 0; k < 4; ++k) {
    std::vector<Point> q = {p.front()};
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      q.emplace_back(0.75 * p[i].first + 0.25 * p[i + 1].first, 0.75 * p[i].second + 0.25 * p[i + 1].second);
      q.emplace_back(0.25 * p[i].first + 0.75 * p[i + 1].first, 0.25 * p[i].second + 0.75 * p[i + 1].second);
    }
    q.push_back(p.back());
    p = q;
  }
  std::vector<Point> out = {p.front()};
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Point from = p[i - 1], to = p[i];
    const int n = static_cast<int>(std::hypot(to.first - from.first, to.second - from.second) / 0.1);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / (n + 1);
      out.emplace_back(from.first + (to.first - from.first) * t, from.second + (to.second - from.second) * t);
    }
    out.push_back(to);
  }
  return out;
}

//! What the made-up segmenter achieves at a confidence threshold (traversable class).
double recallAt(double confidence) { return std::clamp(0.97 - 0.7 * (confidence - 0.25), 0.3, 0.99); }
double precisionAt(double confidence) { return std::clamp(0.86 + 0.3 * (confidence - 0.25), 0.5, 0.99); }

//! The .json beside `png` (records::geometryJson), for an image of `img`'s size.
void writeGeometry(const std::string& png, const cv::Mat& img, double ox, double oy, double res,
                   const std::string& frame_id) {
  records::GridGeometry g;
  g.origin_x = ox;
  g.origin_y = oy;
  g.resolution = res;
  g.width = static_cast<unsigned>(img.cols);
  g.height = static_cast<unsigned>(img.rows);
  g.frame_id = frame_id;
  writeFile(records::geometryPathOf(png), records::geometryJson(g));
}

void writePng(const std::string& path, const cv::Mat& img) {
  std::vector<unsigned char> buf;
  cv::imencode(".png", img, buf);
  writeFile(path, std::string(buf.begin(), buf.end()));
}

//! Top-down image of the world: soil, grass, canopies over trunks, the rock (hidden under grass).
cv::Mat drawTopDown(const SyntheticWorld& w, std::uint64_t seed) {
  const int W = static_cast<int>(w.width / w.resolution), H = static_cast<int>(w.height / w.resolution);
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(92, 122, 150));  // dry soil, BGR
  Rng rng = makeRng(seed, "synthetic/texture");
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(x / w.resolution), static_cast<int>(H - y / w.resolution));
  };
  // Grass patch: tufts of varying green.
  const cv::Rect grass(px(w.grass[0], w.grass[3]), px(w.grass[2], w.grass[1]));
  cv::rectangle(img, grass, cv::Scalar(60, 150, 95), cv::FILLED);
  for (int i = 0; i < grass.area() / 14; ++i) {
    const int x = grass.x + static_cast<int>(rng() % static_cast<unsigned>(grass.width));
    const int y = grass.y + static_cast<int>(rng() % static_cast<unsigned>(grass.height));
    const int g = 120 + static_cast<int>(rng() % 90);
    cv::circle(img, {x, y}, 1 + static_cast<int>(rng() % 2), cv::Scalar(40, g, 70), cv::FILLED);
  }
  if (w.rock) {
    const auto [x, y, r] = *w.rock;
    cv::circle(img, px(x, y), static_cast<int>(r / w.resolution), cv::Scalar(120, 135, 130), cv::FILLED,
               cv::LINE_AA);
    cv::circle(img, px(x, y), static_cast<int>(r / w.resolution), cv::Scalar(60, 150, 95), 2, cv::LINE_AA);
  }
  for (const auto& [x, y, r] : w.trees) {
    cv::circle(img, px(x, y), static_cast<int>(1.1 / w.resolution), cv::Scalar(40, 95, 45), cv::FILLED,
               cv::LINE_AA);
    cv::circle(img, px(x, y), static_cast<int>(r / w.resolution), cv::Scalar(30, 55, 85), cv::FILLED,
               cv::LINE_AA);
  }
  return img;
}

//! Nav2 costs of a window of the world [origin, size] at `res`, as the local costmap would hold
//! them at the end of a run: trees (and the grass the LiDAR sees, unless the layer cleared it)
//! lethal, inflated; the rock cleared by `clear`, kept by `respect_obstacles`.
cv::Mat costWindow(const SyntheticWorld& w, const GoalRecord& r, double ox, double oy, double size_x,
                   double size_y, double res) {
  const int W = static_cast<int>(std::lround(size_x / res)), H = static_cast<int>(std::lround(size_y / res));
  cv::Mat lethal(H, W, CV_8U, cv::Scalar(0));
  for (int row = 0; row < H; ++row) {
    for (int col = 0; col < W; ++col) {
      const double x = ox + (col + 0.5) * res, y = oy + (H - row - 0.5) * res;
      bool solid = false;
      for (const auto& [tx, ty, tr] : w.trees) solid |= std::hypot(x - tx, y - ty) <= tr;
      const bool in_grass = x >= w.grass[0] && x <= w.grass[2] && y >= w.grass[1] && y <= w.grass[3];
      // The LiDAR paints tall grass as obstacles, with gaps between stems.
      const std::uint64_t cell =
          splitMix64((static_cast<std::uint64_t>(row) << 32) | static_cast<std::uint64_t>(col));
      const bool grass_hit = in_grass && cell % 5 != 0;
      const bool rock = w.rock && std::hypot(x - (*w.rock)[0], y - (*w.rock)[1]) <= (*w.rock)[2];
      if (grass_hit && !r.layer) solid = true;
      if (rock && (!r.layer || r.clearing_policy == records::ClearingPolicy::kRespectObstacles)) solid = true;
      if (solid) lethal.at<uchar>(row, col) = 1;
    }
  }
  cv::Mat free_mask = lethal == 0, dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat cost(H, W, CV_8U);
  for (int row = 0; row < H; ++row) {
    for (int col = 0; col < W; ++col) {
      const double d = dist.at<float>(row, col) * res;
      unsigned char c = costmap::FREE_SPACE;
      if (lethal.at<uchar>(row, col)) {
        c = costmap::LETHAL_OBSTACLE;
      } else if (d <= kInscribed) {
        c = costmap::INSCRIBED_INFLATED_OBSTACLE;
      } else if (d <= kInflationRadius) {
        c = static_cast<unsigned char>(252.0 * std::exp(-kCostScaling * (d - kInscribed)));
      }
      cost.at<uchar>(row, col) = c;
    }
  }
  return cost;
}

cv::Mat paletteImage(const cv::Mat& cost) {
  cv::Mat out(cost.rows, cost.cols, CV_8UC4);
  for (int row = 0; row < cost.rows; ++row) {
    for (int col = 0; col < cost.cols; ++col) {
      const auto c = rvizCostmapColour(cost.at<uchar>(row, col));
      out.at<cv::Vec4b>(row, col) = cv::Vec4b(c[2], c[1], c[0], c[3]);  // BGRA
    }
  }
  return out;
}

//! An events.jsonl line as the engine writes a navigator event (navigation::navEventToJson plus
//! the goal index), with the fields the made-up model knows: time [s], name, abort reason.
std::string eventLine(double t, NavEventType type, const std::string& reason, int goal_index) {
  nlohmann::ordered_json j;
  j["t"] = t;
  j["event"] = navigation::navEventTypeName(type);
  if (!reason.empty()) j["reason"] = reason;
  j["goal_index"] = goal_index;
  return j.dump() + "\n";
}

//! The navigator event that ends goal `r`: reached or aborted; none when the run failed.
std::optional<NavEventType> endEvent(const GoalRecord& r) {
  if (r.outcome == records::Outcome::kSucceeded) return NavEventType::kGoalReached;
  if (r.outcome == records::Outcome::kAborted) return NavEventType::kAborted;
  return std::nullopt;
}

void writeCsvPoints(std::ostringstream& out, int goal, const std::vector<Point>& pts, bool with_time) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    char buf[128];
    if (with_time) {
      const double yaw = i + 1 < pts.size()
                             ? std::atan2(pts[i + 1].second - pts[i].second, pts[i + 1].first - pts[i].first)
                             : 0.0;
      std::snprintf(buf, sizeof buf, "%.2f,%.3f,%.3f,%.4f,%d\n", 0.1 / kSpeed * static_cast<double>(i),
                    pts[i].first, pts[i].second, yaw, goal);
    } else {
      std::snprintf(buf, sizeof buf, "%d,%.3f,%.3f\n", goal, pts[i].first, pts[i].second);
    }
    out << buf;
  }
}

}  // namespace

SyntheticWorld syntheticWorld(std::uint64_t seed, bool with_rock) {
  SyntheticWorld w;
  Rng rng = makeRng(seed, "synthetic/world");
  for (double x = 1.5; x < w.width; x += 3.0) {
    w.trees.push_back({x + uniform(rng, -0.2, 0.2), 1.0, uniform(rng, 0.3, 0.4)});
    w.trees.push_back({x + uniform(rng, -0.2, 0.2), w.height - 1.0, uniform(rng, 0.3, 0.4)});
  }
  w.grass[0] = 9.0 + uniform(rng, -1.0, 1.0);
  w.grass[2] = w.grass[0] + 5.0 + uniform(rng, 0.0, 1.5);
  w.grass[1] = 2.2;
  w.grass[3] = 8.6 + uniform(rng, 0.0, 1.4);  // how much corridor the grass leaves above it
  if (with_rock)
    w.rock = std::array<double, 3>{0.5 * (w.grass[0] + w.grass[2]) + uniform(rng, -0.5, 0.5), 6.0, 0.25};
  return w;
}

std::vector<GoalRecord> syntheticRun(const std::string& scenario, const std::string& hash, std::uint64_t seed,
                                     const SyntheticArm& arm, const std::string& mode, int goals,
                                     bool with_rock) {
  const SyntheticWorld w = syntheticWorld(seed, with_rock);
  Rng luck = makeRng(seed, "synthetic/luck/" + scenario);  // shared by the arms of a seed
  Rng own = makeRng(seed, "synthetic/arm/" + scenario + "/" + arm.name);
  const bool is_static = mode == "static";
  std::vector<GoalRecord> out;
  // Static runs stand in front of the grass (the paper's Fig. 8); closed-loop runs cross the block.
  Point at = is_static ? Point{w.grass[0] - 2.5, 6.0} : Point{2.0, 6.0};
  for (int g = 0; g < goals; ++g) {
    GoalRecord r;
    r.scenario = scenario;
    r.scenario_hash = hash;
    r.seed = seed;
    r.variant = arm.name;
    r.run_id = records::runId(scenario, seed, arm.name);
    r.layer = arm.layer;
    if (arm.layer) r.clearing_policy = records::parseClearingPolicy(arm.clearing_policy);
    r.mode = records::parseRunMode(mode);
    r.goal_index = g;
    r.goal_count = goals;
    const double far = is_static ? w.grass[2] + 2.5 : 22.0;
    const Point goal{g % 2 == 0 ? far : 2.0, 6.0 + uniform(luck, -1.5, 1.5)};
    r.start_x = at.first;
    r.start_y = at.second;
    r.goal_x = goal.first;
    r.goal_y = goal.second;
    r.straight_line = std::hypot(goal.first - at.first, goal.second - at.second);
    r.optimal_length = r.straight_line * (with_rock ? 1.012 : 1.0);
    const double u = uniform(luck, 0, 1);
    const double recall = arm.layer ? recallAt(arm.confidence) : 0.0;
    double ratio = 1.0;
    if (!arm.layer) {
      // Grass is an obstacle: around it through the corridor above, if the robot fits.
      r.outcome = w.gap() >= 1.0 ? records::Outcome::kSucceeded : records::Outcome::kAborted;
      r.abort_reason = r.outcome == records::Outcome::kAborted ? "planner:NoValidPath" : "";
      ratio = lengthOf(detourPath(w, at, goal)) / r.straight_line * (1.0 + uniform(own, 0.0, 0.02));
    } else {
      // Through the grass; a segmenter that misses grass leaves obstacles the robot cannot pass.
      const double p_abort = std::clamp((0.92 - recall) * 1.5, 0.0, 0.8);
      r.outcome = u < p_abort ? records::Outcome::kAborted : records::Outcome::kSucceeded;
      r.abort_reason = r.outcome == records::Outcome::kAborted ? "no_progress" : "";
      ratio = 1.02 + uniform(own, 0.0, 0.04) +
              (arm.clearing_policy == "respect_obstacles" && with_rock ? 0.02 : 0.0);
    }
    const bool ok = r.outcome == records::Outcome::kSucceeded;
    r.planned_length = (!arm.layer && !ok) ? std::optional<double>()
                                           : std::optional<double>(r.straight_line * (ratio - 0.01));
    if (is_static) {
      r.driven_length = 0;
      r.time_to_goal = 0;
      r.sim_time = 3.0;
    } else {
      r.driven_length = ok ? r.straight_line * ratio : uniform(own, 1.0, 5.0);
      r.time_to_goal = ok ? r.driven_length / kSpeed : 45.0 + uniform(own, 0, 10);
      r.recoveries = ok ? (u > 0.85 ? 1 : 0) : 6;
      r.replans = static_cast<int>(r.time_to_goal);
      r.sim_time = r.time_to_goal;
    }
    // The rock hidden in grass: `clear` drives over it, `respect_obstacles` keeps it an obstacle.
    r.min_clearance = 0.6 + uniform(own, 0.0, 0.3);
    if (w.rock && arm.layer && arm.clearing_policy == "clear" && !is_static) {
      r.false_clears = 9;
      if (u < 0.7) {
        r.collisions.push_back({100, "rock", 0.5 * r.time_to_goal, true});
        r.hidden_rock_contacts = 1;
        r.min_clearance = 0.0;
      }
    } else if (w.rock && arm.layer && arm.clearing_policy == "clear") {
      r.false_clears = 9;
    }
    if (arm.layer) {
      const std::uint64_t frames =
          static_cast<std::uint64_t>(std::max(2.0, 2.0 * r.sim_time));  // 2 Hz inference
      const double trav = 256000 * 0.38 * static_cast<double>(frames),
                   obst = 256000 * 0.12 * static_cast<double>(frames);
      const double precision = precisionAt(arm.confidence);
      r.segmentation.frames = frames;
      r.segmentation.tp[1] = static_cast<std::uint64_t>(trav * recall);
      r.segmentation.fn[1] = static_cast<std::uint64_t>(trav * (1.0 - recall));
      r.segmentation.fp[1] = static_cast<std::uint64_t>(trav * recall * (1.0 / precision - 1.0));
      r.segmentation.tp[0] = static_cast<std::uint64_t>(obst * 0.9);
      r.segmentation.fn[0] = static_cast<std::uint64_t>(obst * 0.1);
      r.segmentation.fp[0] = static_cast<std::uint64_t>(obst * 0.9 * 0.12);
      // Instances per goal: four vegetation patches, of which the segmenter finds round(4 recall)
      // at confidence 0.9 and invents one at 0.4; one obstacle, found at 0.8, and a false one at 0.3.
      ClassDetections& trav_inst = r.segmentation.instances.at(1);
      trav_inst.ground_truth = 4;
      trav_inst.bins[900].tp = static_cast<std::uint64_t>(std::lround(4.0 * recall));
      trav_inst.bins[400].fp = 1;
      ClassDetections& obst_inst = r.segmentation.instances.at(0);
      obst_inst.ground_truth = 1;
      obst_inst.bins[800].tp = 1;
      obst_inst.bins[300].fp = 1;
    }
    r.rtf = 38.0 + uniform(own, 0.0, 14.0);
    r.wall_time = r.sim_time / r.rtf;
    out.push_back(r);
    if (ok && !is_static) at = goal;
  }
  return out;
}

void writeRunFolder(const std::string& dir, const std::vector<GoalRecord>& records, const SyntheticWorld& w,
                    const std::string& scenario_yaml) {
  fs::create_directories(dir);
  std::string lines, events;
  std::ostringstream traj, plan;
  traj << records::kTrajectoryHeader;
  plan << records::kPlanHeader;
  Point end = records.empty() ? Point{2.0, 6.0} : Point{records.front().start_x, records.front().start_y};
  for (const auto& r : records) {
    lines += records::toJsonLine(r) + "\n";
    events += eventLine(0.0, NavEventType::kGoalAccepted, "", r.goal_index);
    if (const auto last = endEvent(r))
      events += eventLine(r.time_to_goal, *last, r.abort_reason, r.goal_index);
    const Point a{r.start_x, r.start_y}, b{r.goal_x, r.goal_y};
    // Without the layer the model drives around the grass; records made up by a test may have any
    // length, drawn as a bowed path of that length.
    const auto around = detourPath(w, a, b);
    const auto shaped = [&](double length) {
      return !r.layer && length >= 0.97 * lengthOf(around)
                 ? around
                 : pathOfLength(a, b, std::max(length, r.straight_line));
    };
    if (r.planned_length) writeCsvPoints(plan, r.goal_index, shaped(*r.planned_length), false);
    if (r.mode != records::RunMode::kStatic && r.driven_length > 0) {
      const bool ok = r.outcome == records::Outcome::kSucceeded;
      auto pts = shaped(ok ? r.driven_length : r.straight_line * 1.3);
      if (!ok) pts = truncated(pts, r.driven_length);
      if (!pts.empty()) end = pts.back();
      writeCsvPoints(traj, r.goal_index, pts, true);
    } else {
      end = a;
    }
  }
  const fs::path d(dir);
  const auto at = [&](const char* name) { return (d / name).string(); };
  writeFile(at(records::run_file::kRecords), lines);
  writeFile(at(records::run_file::kEvents), events);
  writeFile(at(records::run_file::kTrajectory), traj.str());
  writeFile(at(records::run_file::kPlan), plan.str());
  writeFile(at(records::run_file::kScenario), scenario_yaml);
  // The pipeline's counters as the engine writes them (runner/run_artefacts.cpp); the report reads
  // the segmenter's name.
  std::uint64_t segmented = 0;
  for (const auto& r : records) segmented += r.segmentation.frames;
  writeFile(at(records::run_file::kPerception),
            nlohmann::ordered_json{{"segmenter", "oracle"}, {"segmented", segmented}}.dump(2) + "\n");
  const cv::Mat top = drawTopDown(w, records.empty() ? 0 : records.front().seed);
  writePng(at(records::run_file::kTopDown), top);
  writeGeometry(at(records::run_file::kTopDown), top, 0.0, 0.0, w.resolution, msgs::frames::kMap);
  if (records.empty()) return;
  // Local: a rolling 8 m window around where the robot ended (static: its start pose).
  const double size = 8.0, res = 0.05;
  const double ox = std::round((end.first - size / 2) / res) * res,
               oy = std::round((end.second - size / 2) / res) * res;
  const cv::Mat local = paletteImage(costWindow(w, records.back(), ox, oy, size, size, res));
  writePng(at(records::run_file::kLocalCostmap), local);
  writeGeometry(at(records::run_file::kLocalCostmap), local, ox, oy, res, msgs::frames::kOdom);
  const cv::Mat global = paletteImage(costWindow(w, records.back(), 0.0, 0.0, w.width, w.height, 0.1));
  writePng(at(records::run_file::kGlobalCostmap), global);
  writeGeometry(at(records::run_file::kGlobalCostmap), global, 0.0, 0.0, 0.1, msgs::frames::kMap);
  // The costmap moments (records::MomentIndex) up to the run's end: the model's costmaps do not
  // change over time, so each moment shows the final ones; with the layer the robot drives into
  // the grass, 7 s after its start.
  double total = 0.0;
  for (const auto& r : records) total += r.sim_time;
  records::MomentIndex m;
  for (double t = 0.0; t <= total + 1e-9; t += records::kMomentPeriod) {
    m.times.push_back(t);
    for (const auto& [which, img, x, y, r, frame] :
         {std::make_tuple("local", &local, ox, oy, res, msgs::frames::kOdom),
          std::make_tuple("global", &global, 0.0, 0.0, 0.1, msgs::frames::kMap)}) {
      const std::string png = (d / records::momentPngPath(which, t)).string();
      fs::create_directories(fs::path(png).parent_path());
      writePng(png, *img);
      writeGeometry(png, *img, x, y, r, frame);
    }
  }
  if (records.front().layer && records.front().mode != records::RunMode::kStatic) m.first_vegetation = 7.0;
  writeFile((d / records::kMomentIndex).string(), records::momentsJson(m));
}

void writeResultFolder(const std::string& dir, const std::vector<GoalRecord>& records,
                       const FolderOptions& o) {
  fs::create_directories(dir);
  struct Scen {
    std::string name, hash;
    std::set<std::uint64_t> seeds;
    std::vector<std::string> variants;
  };
  std::vector<Scen> scenarios;
  std::map<std::string, std::vector<GoalRecord>> runs;
  std::vector<std::string> run_order;
  std::string lines;
  for (const auto& r : records) {
    auto it =
        std::find_if(scenarios.begin(), scenarios.end(), [&](const Scen& s) { return s.name == r.scenario; });
    if (it == scenarios.end()) {
      scenarios.push_back(
          {r.scenario, r.scenario_hash.empty() ? runner::hashHex(r.scenario) : r.scenario_hash, {}, {}});
      it = scenarios.end() - 1;
    }
    it->seeds.insert(r.seed);
    if (std::find(it->variants.begin(), it->variants.end(), r.variant) == it->variants.end())
      it->variants.push_back(r.variant);
    if (!runs.count(r.run_id)) run_order.push_back(r.run_id);
    runs[r.run_id].push_back(r);
    lines += records::toJsonLine(r) + "\n";
  }
  nlohmann::ordered_json m;
  m["suite"] = o.suite;
  m["command"] = "synthetic (tests/runner/support/synthetic_results.cpp)";
  m["git_revision"] = "synthetic";
  m["version"] = "0.0.0";
  m["machine"] = "none: synthetic records";
  m["shard"] = o.shard;
  if (!o.note.empty()) m["note"] = o.note;
  m["runs_in_shard"] = runs.size();
  nlohmann::ordered_json scen = nlohmann::ordered_json::array();
  for (const auto& s : scenarios) {
    scen.push_back({{"name", s.name},
                    {"path", "synthetic/" + s.name + ".yaml"},
                    {"hash", s.hash},
                    {"seeds", std::vector<std::uint64_t>(s.seeds.begin(), s.seeds.end())},
                    {"variants", s.variants}});
  }
  m["scenarios"] = scen;
  writeFile((fs::path(dir) / "suite.json").string(), m.dump(2) + "\n");
  writeFile((fs::path(dir) / "runs.jsonl").string(), lines);
  runner::writeSummaryCsv(dir);
  if (!o.artefacts) return;
  for (const auto& id : run_order) {
    const auto& recs = runs[id];
    const auto& r = recs.front();
    const auto pit = o.pipeline_by_variant.find(r.variant);
    const std::string pipeline =
        pit == o.pipeline_by_variant.end() ? "{segmenter: {backend: oracle}}" : pit->second;
    const std::string yaml = "name: " + r.scenario +
                             "\nmode: " + records::toString(r.mode.value_or(records::RunMode::kClosedLoop)) +
                             "\nseed: " + std::to_string(r.seed) + "\nvariant: {name: " + r.variant +
                             ", layer: " + (r.layer ? "true" : "false") + "}\npipeline: " + pipeline + "\n";
    writeRunFolder((fs::path(dir) / "runs" / id).string(), recs,
                   syntheticWorld(r.seed, o.rock_scenarios.count(r.scenario) > 0), yaml);
  }
}

void writeExampleSuite(const std::string& dir, int seeds) {
  std::vector<GoalRecord> recs;
  FolderOptions o;
  o.suite = "example";
  o.note = "Synthetic data (tests/runner/support/synthetic_results.cpp): shows the report, measures nothing.";
  o.rock_scenarios = {"hidden_rock"};
  const auto add = [&](const std::string& scenario, int n, const std::vector<SyntheticArm>& arms,
                       const std::string& mode, bool rock) {
    for (int s = 0; s < n; ++s) {
      for (const auto& arm : arms) {
        const auto run = syntheticRun(scenario, runner::hashHex(scenario), static_cast<std::uint64_t>(s), arm,
                                      mode, 1, rock);
        recs.insert(recs.end(), run.begin(), run.end());
      }
    }
  };
  const SyntheticArm off{"layer_off", false, "", 0.25}, on{"layer_on", true, "clear", 0.25};
  add("grass_crossing", seeds, {off, on}, "closed_loop", false);
  add("hidden_rock", std::max(2, seeds / 2),
      {off, {"clear", true, "clear", 0.25}, {"respect", true, "respect_obstacles", 0.25}}, "closed_loop",
      true);
  add("segmenter_sweep", std::max(2, seeds / 2),
      {off,
       {"conf_025", true, "clear", 0.25},
       {"conf_045", true, "clear", 0.45},
       {"conf_065", true, "clear", 0.65}},
      "closed_loop", false);
  add("static_fig8", 2, {off, on}, "static", false);
  const std::map<std::string, std::string> confidence = {
      {"conf_025", "0.25"}, {"conf_045", "0.45"}, {"conf_065", "0.65"}};
  for (const auto& [v, c] : confidence)
    o.pipeline_by_variant[v] = "{segmenter: {backend: oracle, confidence: " + c + "}}";
  writeResultFolder(dir, recs, o);
}

std::string exampleFolder(const std::string& name, int seeds) {
  const std::string dir = freshDir(name);
  writeExampleSuite(dir, seeds);
  return dir;
}

GoalRecord goal(const std::string& scenario, std::uint64_t seed, const std::string& variant, bool layer,
                bool succeeded, double driven, int goal_index) {
  GoalRecord r;
  r.scenario = scenario;
  r.scenario_hash = runner::hashHex(scenario);
  r.seed = seed;
  r.variant = variant;
  r.run_id = records::runId(scenario, seed, variant);
  r.layer = layer;
  if (layer) r.clearing_policy = records::ClearingPolicy::kClear;
  r.mode = records::RunMode::kClosedLoop;
  r.goal_index = goal_index;
  r.goal_count = goal_index + 1;
  r.start_x = 2;
  r.start_y = 6;
  r.goal_x = 12;
  r.goal_y = 6;
  r.straight_line = 10.0;
  r.optimal_length = 10.0;
  r.outcome = succeeded ? records::Outcome::kSucceeded : records::Outcome::kAborted;
  r.abort_reason = succeeded ? "" : "planner:NoValidPath";
  r.planned_length = succeeded ? std::optional<double>(driven) : std::nullopt;
  r.driven_length = succeeded ? driven : 4.0;
  r.time_to_goal = r.driven_length / kSpeed;
  r.min_clearance = 0.5;
  r.sim_time = r.time_to_goal;
  r.rtf = 40.0;
  r.wall_time = r.sim_time / r.rtf;
  return r;
}

std::array<unsigned char, 4> rvizCostmapColour(unsigned char cost) {
  // Nav2 Costmap2DPublisher: 0 -> 0, 253 -> 99, 254 -> 100, 255 -> -1, else 1 + 97 (c - 1) / 251.
  int occ;
  if (cost == costmap::FREE_SPACE) {
    occ = 0;
  } else if (cost == costmap::INSCRIBED_INFLATED_OBSTACLE) {
    occ = 99;
  } else if (cost == costmap::LETHAL_OBSTACLE) {
    occ = 100;
  } else if (cost == costmap::NO_INFORMATION) {
    occ = -1;
  } else {
    occ = 1 + (97 * (cost - 1)) / 251;
  }
  // rviz_default_plugins makeCostmapPalette.
  if (occ == 0) return {0, 0, 0, 0};
  if (occ == -1) return {0x70, 0x89, 0x86, 255};
  if (occ == 99) return {0, 255, 255, 255};
  if (occ == 100) return {255, 0, 255, 255};
  const auto v = static_cast<unsigned char>((255 * occ) / 100);
  return {v, 0, static_cast<unsigned char>(255 - v), 255};
}

std::string freshDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ob_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace ob::test
