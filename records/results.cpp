#include "records/results.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/json_text.hpp"

namespace ob::records {
namespace {

using nlohmann::ordered_json;

template <class T>
ordered_json opt(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

template <class T>
std::optional<T> getOpt(const ordered_json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<T>();
}

std::string csvNumber(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream ss;
  ss.precision(10);
  ss << v;
  return ss.str();
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

//! The text of an optional enum: "" when unset.
template <class E>
std::string textOf(const std::optional<E>& v) {
  return v ? toString(*v) : "";
}

constexpr Outcome kOutcomes[] = {Outcome::kSucceeded, Outcome::kAborted, Outcome::kError, Outcome::kNotRun};
constexpr RunMode kModes[] = {RunMode::kClosedLoop, RunMode::kStatic};
constexpr ClearingPolicy kPolicies[] = {ClearingPolicy::kClear, ClearingPolicy::kReduce,
                                        ClearingPolicy::kRespectObstacles, ClearingPolicy::kDecay};

template <class E, std::size_t N>
std::optional<E> parseEnum(const E (&all)[N], const std::string& text) {
  for (const E e : all) {
    if (text == toString(e)) return e;
  }
  return std::nullopt;
}

//! An enum field of a record: "" (or absent, for `fallback`) is unset; other text must name a value.
template <class E, std::size_t N>
std::optional<E> enumField(const ordered_json& j, const char* key, const E (&all)[N], const char* fallback,
                           const char* expected, const std::string& where) {
  const std::string text = j.value(key, std::string(fallback));
  if (text.empty()) return std::nullopt;
  if (const auto e = parseEnum(all, text)) return e;
  throw UserError(where + ": malformed run record: " + key + ": expected " + expected + ", got \"" + text +
                  "\"");
}

//! Instance counts as runs.jsonl holds them: per class {"ground_truth": n, "bins": [[bin, tp, fp],
//! ...]} with bin = confidence * 1000 (common/detection_metrics.hpp), only bins with a prediction.
ordered_json instancesJson(const DetectionCounts& counts) {
  ordered_json classes = ordered_json::array();
  for (const auto& c : counts.classes) {
    ordered_json bins = ordered_json::array();
    for (const auto& [bin, b] : c.bins) bins.push_back({bin, b.tp, b.fp});
    classes.push_back({{"ground_truth", c.ground_truth}, {"bins", bins}});
  }
  return classes;
}

DetectionCounts instancesFromJson(const ordered_json& j, const std::string& where) {
  DetectionCounts counts;
  for (const auto& c : j) {
    ClassDetections cd;
    cd.ground_truth = c.at("ground_truth").get<std::uint64_t>();
    for (const auto& b : c.at("bins")) {
      const std::string expected =
          ": malformed run record: segmentation.instances: expected bins as [bin, tp, fp] ";
      if (!b.is_array() || b.size() != 3)
        throw UserError(where + expected + "(3 numbers), got " + dumpJson(b));
      const int bin = b.at(0).get<int>();
      if (bin < 0 || bin > kScoreBins)
        throw UserError(where + expected + "with a confidence bin in 0.." + std::to_string(kScoreBins) +
                        ", got " + std::to_string(bin));
      const std::uint64_t tp = b.at(1).get<std::uint64_t>(), fp = b.at(2).get<std::uint64_t>();
      if (tp + fp == 0)
        throw UserError(where + expected + "with at least one prediction, got " + dumpJson(b));
      if (cd.bins.count(bin) != 0)
        throw UserError(where + expected + "each bin once, got bin " + std::to_string(bin) + " twice");
      cd.bins[bin] = {tp, fp};
    }
    counts.classes.push_back(std::move(cd));
  }
  return counts;
}

}  // namespace

SegmentationCounts& SegmentationCounts::operator+=(const SegmentationCounts& other) {
  for (int k = 0; k < 2; ++k) {
    tp[k] += other.tp[k];
    fp[k] += other.fp[k];
    fn[k] += other.fn[k];
  }
  frames += other.frames;
  instances += other.instances;
  return *this;
}

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::kSucceeded:
      return "succeeded";
    case Outcome::kAborted:
      return "aborted";
    case Outcome::kError:
      return "error";
    case Outcome::kNotRun:
      return "not_run";
  }
  return "?";
}

const char* toString(RunMode m) { return m == RunMode::kStatic ? "static" : "closed_loop"; }

const char* toString(ClearingPolicy p) {
  switch (p) {
    case ClearingPolicy::kClear:
      return "clear";
    case ClearingPolicy::kReduce:
      return "reduce";
    case ClearingPolicy::kRespectObstacles:
      return "respect_obstacles";
    case ClearingPolicy::kDecay:
      return "decay";
  }
  return "?";
}

std::optional<Outcome> parseOutcome(const std::string& text) { return parseEnum(kOutcomes, text); }
std::optional<RunMode> parseRunMode(const std::string& text) { return parseEnum(kModes, text); }
std::optional<ClearingPolicy> parseClearingPolicy(const std::string& text) {
  return parseEnum(kPolicies, text);
}

const std::vector<std::string>& clearingPolicyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ClearingPolicy p : kPolicies) out.emplace_back(toString(p));
    return out;
  }();
  return names;
}

double GoalRecord::pathRatio() const {
  return straight_line > 0 ? driven_length / straight_line : std::numeric_limits<double>::quiet_NaN();
}

std::string toJsonLine(const GoalRecord& r) {
  ordered_json j;
  j["run_id"] = r.run_id;
  j["scenario"] = r.scenario;
  j["scenario_hash"] = r.scenario_hash;
  j["seed"] = r.seed;
  j["variant"] = r.variant;
  j["layer"] = r.layer;
  j["clearing_policy"] = textOf(r.clearing_policy);
  j["mode"] = textOf(r.mode);
  j["goal_index"] = r.goal_index;
  j["goal_count"] = r.goal_count;
  j["start"] = {r.start_x, r.start_y, r.start_yaw};
  j["goal"] = {r.goal_x, r.goal_y, r.goal_yaw};
  j["outcome"] = toString(r.outcome);
  j["abort_reason"] = r.abort_reason;
  if (!r.error.empty()) j["error"] = r.error;
  j["planned_length"] = opt(r.planned_length);
  j["optimal_length"] = opt(r.optimal_length);
  j["driven_length"] = r.driven_length;
  j["straight_line"] = r.straight_line;
  j["time_to_goal"] = r.time_to_goal;
  j["recoveries"] = r.recoveries;
  j["replans"] = r.replans;
  ordered_json cols = ordered_json::array();
  for (const auto& c : r.collisions) {
    cols.push_back({{"object_id", c.object_id}, {"kind", c.kind}, {"t", c.t}, {"hidden", c.hidden}});
  }
  j["collisions"] = cols;
  j["false_clears"] = r.false_clears;
  j["hidden_rock_contacts"] = r.hidden_rock_contacts;
  j["min_clearance"] = opt(r.min_clearance);
  const auto& l = r.localisation;
  j["localisation"] = {{"mode", l.mode},
                       {"error_xy", {l.mean_xy, l.max_xy}},
                       {"error_yaw", {l.mean_yaw, l.max_yaw}},
                       {"lost_threshold", l.lost_threshold},
                       {"collisions_while_lost", l.collisions_while_lost},
                       {"false_clears_while_lost", l.false_clears_while_lost}};
  const auto& s = r.segmentation;
  j["segmentation"] = {{"frames", s.frames},
                       {"tp", {s.tp[0], s.tp[1]}},
                       {"fp", {s.fp[0], s.fp[1]}},
                       {"fn", {s.fn[0], s.fn[1]}},
                       {"instances", instancesJson(s.instances)}};
  j["sim_time"] = r.sim_time;
  j["wall_time"] = r.wall_time;
  j["rtf"] = r.rtf;
  return dumpJson(j);
}

GoalRecord fromJsonLine(const std::string& line, const std::string& where) {
  GoalRecord r;
  try {
    const ordered_json j = ordered_json::parse(line);
    r.run_id = j.at("run_id").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.scenario_hash = j.value("scenario_hash", "");
    r.seed = j.at("seed").get<std::uint64_t>();
    r.variant = j.at("variant").get<std::string>();
    r.layer = j.value("layer", true);
    r.clearing_policy = enumField(j, "clearing_policy", kPolicies, "",
                                  "clear, reduce, respect_obstacles, decay or \"\"", where);
    r.mode = enumField(j, "mode", kModes, "closed_loop", "closed_loop, static or \"\"", where);
    r.goal_index = j.at("goal_index").get<int>();
    r.goal_count = j.at("goal_count").get<int>();
    const auto& st = j.at("start");
    r.start_x = st.at(0);
    r.start_y = st.at(1);
    r.start_yaw = st.at(2);
    const auto& g = j.at("goal");
    r.goal_x = g.at(0);
    r.goal_y = g.at(1);
    r.goal_yaw = g.at(2);
    const std::string outcome = j.at("outcome").get<std::string>();
    const auto parsed = parseOutcome(outcome);
    if (!parsed) {
      throw UserError(
          where + ": malformed run record: outcome: expected succeeded, aborted, error or not_run, got \"" +
          outcome + "\"");
    }
    r.outcome = *parsed;
    r.abort_reason = j.value("abort_reason", "");
    r.error = j.value("error", "");
    r.planned_length = getOpt<double>(j, "planned_length");
    r.optimal_length = getOpt<double>(j, "optimal_length");
    r.driven_length = j.value("driven_length", 0.0);
    r.straight_line = j.value("straight_line", 0.0);
    r.time_to_goal = j.value("time_to_goal", 0.0);
    r.recoveries = j.value("recoveries", 0);
    r.replans = j.value("replans", 0);
    if (j.contains("collisions")) {
      for (const auto& c : j["collisions"]) {
        r.collisions.push_back({c.at("object_id").get<int>(), c.at("kind").get<std::string>(),
                                c.value("t", 0.0), c.value("hidden", false)});
      }
    }
    r.false_clears = j.value("false_clears", 0);
    r.hidden_rock_contacts = j.value("hidden_rock_contacts", 0);
    r.min_clearance = getOpt<double>(j, "min_clearance");
    if (j.contains("localisation")) {  // records before estimated frames: perfect
      const auto& l = j["localisation"];
      r.localisation.mode = l.value("mode", "perfect");
      r.localisation.mean_xy = l.at("error_xy").at(0);
      r.localisation.max_xy = l.at("error_xy").at(1);
      r.localisation.mean_yaw = l.at("error_yaw").at(0);
      r.localisation.max_yaw = l.at("error_yaw").at(1);
      r.localisation.lost_threshold = l.value("lost_threshold", 0.0);
      r.localisation.collisions_while_lost = l.value("collisions_while_lost", 0);
      r.localisation.false_clears_while_lost = l.value("false_clears_while_lost", 0);
    }
    if (j.contains("segmentation")) {
      const auto& s = j["segmentation"];
      r.segmentation.frames = s.value("frames", std::uint64_t{0});
      for (int c = 0; c < 2; ++c) {
        r.segmentation.tp[c] = s.at("tp").at(c);
        r.segmentation.fp[c] = s.at("fp").at(c);
        r.segmentation.fn[c] = s.at("fn").at(c);
      }
      if (s.contains("instances")) r.segmentation.instances = instancesFromJson(s["instances"], where);
    }
    r.sim_time = j.value("sim_time", 0.0);
    r.wall_time = j.value("wall_time", 0.0);
    r.rtf = j.value("rtf", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(where + ": malformed run record: " + e.what());
  }
  return r;
}

std::vector<GoalRecord> readRunsJsonl(const std::string& path, bool* partial_tail) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<GoalRecord> out;
  std::size_t start = 0;
  int line_no = 0;
  if (partial_tail) *partial_tail = false;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    ++line_no;
    if (nl == std::string::npos) {
      if (partial_tail) *partial_tail = true;
      break;
    }
    const std::string line = text.substr(start, nl - start);
    if (!line.empty()) out.push_back(fromJsonLine(line, path + ":" + std::to_string(line_no)));
    start = nl + 1;
  }
  return out;
}

std::string summaryCsvHeader() {
  return "run_id,scenario,seed,variant,layer,clearing_policy,goal_index,outcome,abort_reason,planned_length,"
         "optimal_length,driven_length,straight_line,path_ratio,time_to_goal,recoveries,collisions,false_"
         "clears,"
         "hidden_rock_contacts,min_clearance,localisation,loc_error_mean,loc_error_max,loc_yaw_error_mean,"
         "loc_yaw_error_max,collisions_while_lost,false_clears_while_lost,sim_time,wall_time,rtf\n";
}

std::string summaryCsvRow(const GoalRecord& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::ostringstream ss;
  ss << csvField(r.run_id) << ',' << csvField(r.scenario) << ',' << r.seed << ',' << csvField(r.variant)
     << ',' << (r.layer ? "on" : "off") << ',' << csvField(textOf(r.clearing_policy)) << ',' << r.goal_index
     << ',' << csvField(toString(r.outcome)) << ',' << csvField(r.abort_reason) << ','
     << csvNumber(r.planned_length.value_or(nan)) << ',' << csvNumber(r.optimal_length.value_or(nan)) << ','
     << csvNumber(r.driven_length) << ',' << csvNumber(r.straight_line) << ',' << csvNumber(r.pathRatio())
     << ',' << csvNumber(r.time_to_goal) << ',' << r.recoveries << ',' << r.collisions.size() << ','
     << r.false_clears << ',' << r.hidden_rock_contacts << ',' << csvNumber(r.min_clearance.value_or(nan))
     << ',' << csvField(r.localisation.mode) << ',' << csvNumber(r.localisation.mean_xy) << ','
     << csvNumber(r.localisation.max_xy) << ',' << csvNumber(r.localisation.mean_yaw) << ','
     << csvNumber(r.localisation.max_yaw) << ',' << r.localisation.collisions_while_lost << ','
     << r.localisation.false_clears_while_lost << ',' << csvNumber(r.sim_time) << ','
     << csvNumber(r.wall_time) << ',' << csvNumber(r.rtf) << '\n';
  return ss.str();
}

}  // namespace ob::records
