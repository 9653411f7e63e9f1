#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "common/atomic_file.hpp"
#include "common/detection_metrics.hpp"
#include "common/error.hpp"
#include "common/version.hpp"
#include "records/run_folder.hpp"
#include "report/artefacts.hpp"
#include "report/figures.hpp"
#include "report/format.hpp"

namespace ob::report {
namespace fs = std::filesystem;
using records::GoalRecord;

namespace {

// The paper's segmentation figures (shared/reference/paper.md): Table I, the row of the chosen
// model, and the test-set scores of Section IV-A.
struct PaperRow {
  const char* what;
  double precision, recall, map50, map50_95;
};
const PaperRow kPaperRows[] = {
    {"paper: yolov8n-seg R, validation set (Table I)", 0.827, 0.773, 0.822, 0.631},
    {"paper: yolov8n-seg R, test set (Sec. IV-A)", 0.832, 0.783, 0.810, 0.632},
};

const Rgb kPlanGreen{25, 255, 0};       // RViz's default Path colour
const Rgb kDrivenWhite{255, 255, 255};  // reads on the dark costmap background

// Where a path / straight-line ratio is shown: why it can be below 1.
const std::string kRatioBelowOne =
    "A path ratio can be below 1: a goal counts as reached once the robot is within the goal "
    "checker's xy_goal_tolerance of it (0.25 m by default), so the driven path may end short of the "
    "goal while the straight line runs to the goal itself.";

//! `--seeds K` that gives `needed` informative pairs at the rate the folder's `seeds` seeds gave
//! `have` ("—" when none was seen: no rate to go by).
std::string seedsFor(int needed, int have, int seeds) {
  if (have <= 0 || seeds <= 0) return kMissing;
  const double per_seed = static_cast<double>(have) / seeds;
  return "`--seeds " + std::to_string(static_cast<long>(std::ceil(needed / per_seed - 1e-9))) + "`";
}

//! A row of the n-too-small table: the test had `have` informative pairs, `major` of them going
//! the more frequent way, over `seeds` seeds.
std::vector<std::string> neededRow(const std::string& scenario, const std::string& comparison,
                                   const std::string& test, int have, int major, int seeds, double alpha) {
  const int minimum = pairsNeededForExactTest(1.0, alpha).value_or(kMinInformativePairs);
  const auto at_split = major < have ? pairsNeededForExactTest(static_cast<double>(major) / have, alpha)
                                     : std::optional<int>(minimum);
  return {scenario,
          comparison,
          test,
          std::to_string(have) + " in " + std::to_string(seeds),
          std::to_string(major) + " : " + std::to_string(have - major),
          std::to_string(minimum),
          seedsFor(minimum, have, seeds),
          at_split ? std::to_string(*at_split) : std::string("never"),
          at_split ? seedsFor(*at_split, have, seeds) : std::string(kMissing)};
}

//! Writes the sections of one report (header, method, overview, per-scenario tables and figures)
//! into a Document, from the analysed suite and the run folders' artefacts.
struct ReportWriter {
  const ResultSet& rs;
  const SuiteAnalysis& an;
  const ReportOptions& o;
  std::vector<std::string>* warnings;
  Document doc;
  std::map<std::string, Rgb> colours;  // variant name -> colour, the same in every figure

  ReportWriter(const ResultSet& r, const SuiteAnalysis& a, const ReportOptions& opt,
               std::vector<std::string>* w)
      : rs(r), an(a), o(opt), warnings(w) {
    std::size_t next = 0;
    for (const auto& s : an.scenarios) {
      for (const auto& v : s.variants) {
        if (!colours.count(v.variant)) colours[v.variant] = armColour(next++);
      }
    }
  }

  //! A figure as drawn: its file (a .png path), alt text, caption and the drawing.
  struct Drawn {
    std::string file, alt, caption;
    FigureImage image;
  };
  void addFigure(Drawn d) {
    doc.figure({std::move(d.file), std::move(d.alt), std::move(d.caption), std::move(d.image.png),
                std::move(d.image.svg)});
  }

  void leftOut(const std::string& figure, const std::string& why) {
    doc.note("Figure left out (" + figure + "): " + why + ".");
    if (warnings) warnings->push_back(figure + ": " + why);
  }

  std::string p(const std::optional<double>& v, const std::string& note) const {
    return v ? fmtP(*v, o.alpha) : note;
  }

  void header();
  void method();
  void overview();
  void statistics();
  void scenario(const ScenarioAnalysis& sa);
  void variantTables(const ScenarioAnalysis& sa);
  void pairedTable(const ScenarioAnalysis& sa);
  void abortTable(const ScenarioAnalysis& sa);
  void mapFigures(const ScenarioAnalysis& sa);
  void sweep(const ScenarioAnalysis& sa);
  void localisation(const ScenarioAnalysis& sa);
  void segmentation();
};

std::string code(const std::string& s) { return s.empty() ? kMissing : "`" + s + "`"; }

std::string seedsText(const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) return kMissing;
  bool consecutive = true;
  for (std::size_t i = 1; i < seeds.size(); ++i) consecutive &= seeds[i] == seeds[i - 1] + 1;
  if (consecutive && seeds.size() > 3)
    return std::to_string(seeds.size()) + " (" + std::to_string(seeds.front()) + ".." +
           std::to_string(seeds.back()) + ")";
  std::string out;
  for (auto s : seeds) out += (out.empty() ? "" : ", ") + std::to_string(s);
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

void ReportWriter::header() {
  const auto& m = rs.manifest;
  doc.heading(1, "orchard-bench report: suite " + (m.suite.empty() ? std::string("(unnamed)") : m.suite));
  if (!m.note.empty()) doc.paragraph("**Note:** " + m.note);
  std::string shards = m.shard == "0/1" ? "whole suite" : "shard " + m.shard + " only: partial results";
  if (!m.merged_from.empty())
    shards = "merged from " + std::to_string(m.merged_from.size()) + " shard folders (" +
             join(m.merged_from) + ")";
  int errors = 0;
  std::set<std::string> runs;
  for (const auto& r : rs.records) {
    errors += r.outcome == records::Outcome::kError;
    runs.insert(r.run_id);
  }
  doc.keyValues({
      {"suite command", code(m.command)},
      {"git revision", code(m.git_revision)},
      {"version", m.version.empty() ? kMissing : m.version},
      {"machine", m.machine.empty() ? kMissing : m.machine},
      {"shards", shards},
      {"results", code(rs.dir) + ": " + std::to_string(rs.records.size()) + " goal records of " +
                      std::to_string(runs.size()) + " runs" +
                      (errors ? ", " + std::to_string(errors) + " of them errors" : std::string())},
      {"report", code(o.command_line) + " (orchard-bench " + versionString() + ", " + gitRevision() + ")"},
  });
  if (rs.partial_tail)
    doc.note(
        "runs.jsonl ends in a cut line (the suite is still running or was killed); that line is ignored.");
  doc.paragraph("**Contents**");
  doc.contents(3);

  Table t;
  t.header = {"scenario",    "mode", "localisation", "file", "hash", "seeds", "variants (baseline first)",
              "goal records"};
  t.right = {false, false, false, false, false, false, false, true};
  bool all_perfect = true;
  for (const auto& sa : an.scenarios) {
    const ScenarioInfo* info = rs.scenario(sa.name);
    std::vector<std::string> vars;
    int n = 0;
    std::set<std::string> hashes, localisers;
    for (const auto& v : sa.variants) vars.push_back(v.variant);
    for (const auto& r : rs.records) {
      if (r.scenario != sa.name) continue;
      ++n;
      if (!r.scenario_hash.empty()) hashes.insert(r.scenario_hash);
      if (r.outcome != records::Outcome::kError) localisers.insert(r.localisation.mode);
    }
    all_perfect = all_perfect && (localisers.empty() || localisers == std::set<std::string>{"perfect"});
    std::string hash = info ? info->hash : (hashes.size() == 1 ? *hashes.begin() : std::string());
    if (info && (hashes.size() > 1 || (hashes.size() == 1 && *hashes.begin() != info->hash))) {
      hash += " (records carry " + join(std::vector<std::string>(hashes.begin(), hashes.end())) + ")";
      if (warnings)
        warnings->push_back(sa.name + ": records were made from another version of the scenario file");
    }
    t.rows.push_back(
        {sa.name, sa.mode ? records::toString(*sa.mode) : kMissing,
         localisers.empty() ? kMissing : join(std::vector<std::string>(localisers.begin(), localisers.end())),
         code(info ? info->path : ""), code(hash), info ? seedsText(info->seeds) : kMissing, join(vars),
         std::to_string(n)});
  }
  doc.heading(2, "Scenarios");
  doc.table(t);
  doc.paragraph(
      std::string("**Localisation.** `perfect`: the robot navigates on the ground-truth pose (map ≡ odom ≡ "
                  "truth), as every scenario did before estimated frames existed, so their numbers stay "
                  "comparable. ") +
      (all_perfect ? "Every scenario here is `perfect`."
                   : "`odometry` (wheel odometry alone after the start fix) and `corrected` (a localiser "
                     "correcting map → odom at a rate, with noise and outages) navigate on estimated frames; "
                     "their scenarios report the localisation error (docs/runner.md)."));
}

void ReportWriter::method() {
  doc.heading(2, "How to read this report");
  doc.bullets({
      "Each scenario's variants are compared with its **baseline**: the variant with the layer off (the "
      "first "
      "such), otherwise the first variant. Goals are paired on (seed, goal index): the variants of one seed "
      "run on the identical world and sensor noise. Differences are variant − baseline.",
      "Goals reached / aborted: Wilson score 95% intervals. Paired outcomes: McNemar's exact test (two-sided "
      "binomial test on the discordant pairs).",
      "Path ratio: driven length / straight-line distance from start to goal (static mode: planned length); "
      "path / optimum: the same over the A* optimum on the ground-truth map. Both, and the time to goal, are "
      "taken over goals the arm reached; their paired tests over goals both arms reached. " +
          kRatioBelowOne,
      "Paired metrics: Wilcoxon signed-rank test on the non-zero differences (exact null distribution for n "
      "≤ 50 "
      "without ties, otherwise the normal approximation with tie and continuity correction), and a "
      "percentile "
      "bootstrap 95% interval of the median difference (" +
          std::to_string(o.resamples) + " resamples, fixed seed: the same results give the same interval).",
      "**n too small**: fewer than " + std::to_string(kMinInformativePairs) +
          " informative pairs (discordant outcomes, non-zero differences); there no two-sided exact test can "
          "reach "
          "p < 0.05, so no p is printed.",
      "p-values in bold are below α = " + fmt(o.alpha, 3) +
          ". Each test stands alone: there is no correction for the many scenarios and metrics, so expect "
          "about "
          "one false flag in twenty tests where nothing differs.",
      "Real-time factor (RTF) and wall times depend on the machine named above; every other number is "
      "determined by the scenario files and seeds.",
  });
}

void ReportWriter::overview() {
  doc.heading(2, "Overview");
  Table t;
  t.header = {"scenario",           "variant vs baseline", "pairs",     "goals reached", "McNemar p",
              "path ratio: median", "Δ median [95% CI]",   "Wilcoxon p"};
  t.right = {false, false, true, true, true, true, true, true};
  for (const auto& sa : an.scenarios) {
    if (sa.comparisons.empty()) {
      t.rows.push_back({sa.name, sa.baseline + " (the only variant)", kMissing, kMissing, kMissing, kMissing,
                        kMissing, kMissing});
      continue;
    }
    for (std::size_t i = 0; i < sa.comparisons.size(); ++i) {
      const auto& c = sa.comparisons[i];
      const auto& base = sa.variants.front();
      const auto& var = sa.variants[i + 1];
      const auto& pr = c.metric("path_ratio");
      const auto& db = base.metric("path_ratio");
      const auto& dv = var.metric("path_ratio");
      const auto rate = [](const VariantSummary& v) {
        return v.goals ? std::to_string(v.succeeded) + "/" + std::to_string(v.goals) : std::string(kMissing);
      };
      t.rows.push_back({sa.name, c.second + " vs " + c.first, std::to_string(c.outcome.pairs),
                        rate(base) + " → " + rate(var), p(c.outcome.p, c.outcome.note),
                        (db.n ? fmt(db.median, 3) : kMissing) + " → " + (dv.n ? fmt(dv.median, 3) : kMissing),
                        fmtSigned(pr.median_diff, 3) + (pr.diff_ci ? " " + fmtInterval(*pr.diff_ci, 3) : ""),
                        p(pr.p, pr.note)});
    }
  }
  doc.table(t);
  doc.note(
      "Goals reached and path ratios read baseline → variant; Δ is the median of the paired differences "
      "(variant − baseline) over goals both reached. " +
      kRatioBelowOne);
  statistics();

  std::vector<RateGroup> rates;
  std::vector<BoxGroup> boxes;
  for (const auto& sa : an.scenarios) {
    RateGroup g{sa.name, {}};
    BoxGroup b{sa.name, {}};
    for (const auto& v : sa.variants) {
      g.bars.push_back({v.variant, colours[v.variant], v.aborted, v.goals, v.aborted_ci});
      b.series.push_back({v.variant, colours[v.variant], v.metric("path_ratio").values});
    }
    rates.push_back(std::move(g));
    boxes.push_back(std::move(b));
  }
  addFigure({"report_figures/abort_rate.png", "Aborted-goal rate per scenario and variant",
             "Aborted goals per scenario and variant, with Wilson 95% intervals; k/n at the right.",
             rateChart("Aborted goals", "aborted goals [%]", rates)});
  addFigure(
      {"report_figures/path_ratio.png", "Path ratio per scenario and variant",
       "Driven path length / straight-line distance of the goals each variant reached (static mode: the "
       "planned path). Box: quartiles; bar: median; whiskers: furthest value within 1.5 IQR; dots: every "
       "goal; dashed: 1.0 (the straight line); below it: goals reached within the goal tolerance, short "
       "of the goal.",
       boxChart("Path length / straight line (goals reached)", "path / straight line", boxes, 1.0)});
}

void ReportWriter::statistics() {
  std::vector<std::string> significant;
  Table small;
  small.header = {"scenario",      "variant vs baseline", "test",           "informative pairs in seeds",
                  "split",         "needs (all one way)", "seeds for that", "needs at this split",
                  "seeds for that"};
  small.right = {false, false, false, true, true, true, true, true, true};
  for (const auto& sa : an.scenarios) {
    for (const auto& c : sa.comparisons) {
      const std::string vs = c.second + " vs " + c.first;
      const std::string who = "`" + sa.name + "`, " + vs + ", ";
      const auto& oc = c.outcome;
      const int discordant = oc.only_first + oc.only_second;
      if (oc.p && *oc.p < o.alpha && oc.pairs > 0) {
        // Paired difference of the reached rates, (c - b) / n, with a Wald 95% interval.
        const double n = oc.pairs, d = (oc.only_second - oc.only_first) / n;
        const double se = std::sqrt(std::max(0.0, discordant - (oc.only_second - oc.only_first) *
                                                                   (oc.only_second - oc.only_first) / n)) /
                          n;
        significant.push_back(who + "goals reached: Δ " + fmtSigned(100.0 * d, 1) + " points " +
                              fmtInterval({100.0 * (d - kZ95 * se), 100.0 * (d + kZ95 * se)}, 1) +
                              " (Wald 95% CI of the paired difference), " + pClause(*oc.p) +
                              " (McNemar exact; " + std::to_string(oc.only_second) + " only " + c.second +
                              ", " + std::to_string(oc.only_first) + " only " + c.first + ")");
      } else if (!oc.p && discordant > 0) {
        small.rows.push_back(neededRow(sa.name, vs, "goals reached (discordant pairs)", discordant,
                                       std::max(oc.only_first, oc.only_second), c.seeds, o.alpha));
      }
      const auto& defs = pairedMetrics();
      for (std::size_t i = 0; i < defs.size() && i < c.metrics.size(); ++i) {
        const auto& m = c.metrics[i];
        const int dec = std::string(defs[i].unit) == "s" ? 1 : 3;
        if (m.p && *m.p < o.alpha) {
          significant.push_back(
              who + defs[i].label + ": Δ median " + fmtSigned(m.median_diff, dec) +
              (m.diff_ci ? " " + fmtInterval(*m.diff_ci, dec) + " (bootstrap 95% CI)" : "") + ", " +
              pClause(*m.p) + " (Wilcoxon " + (m.exact ? "exact" : "normal approx.") +
              ", n = " + std::to_string(m.nonzero) + ")");
        } else if (!m.p && m.nonzero > 0) {
          small.rows.push_back(neededRow(sa.name, vs, std::string(defs[i].label) + " (non-zero differences)",
                                         m.nonzero, std::max(m.positive, m.nonzero - m.positive), c.seeds,
                                         o.alpha));
        }
      }
    }
  }
  if (significant.empty() && small.rows.empty()) return;
  doc.heading(3, "What the tests say");
  if (!significant.empty()) {
    doc.paragraph("**Below α = " + fmt(o.alpha, 3) +
                  "** — the effect (variant − baseline) with its interval, then p:");
    doc.bullets(significant);
  }
  if (!small.rows.empty()) {
    doc.paragraph("**n too small** — how many informative pairs the two-sided exact test needs for p < " +
                  fmt(o.alpha, 2) + ", and the `--seeds` that would give them (estimates):");
    doc.table(small);
    doc.note(
        "Split: informative pairs going the more frequent way : the other. \"Needs (all one way)\": the "
        "fewest with which any exact two-sided test can reach p < α, and then only if every pair goes one "
        "way; \"needs at this split\": McNemar's exact test with the observed split kept (for a metric, the "
        "sign test of the differences' signs: a guide for Wilcoxon, which also weighs their sizes; \"never\" "
        "for an even split). The seeds are an estimate: the informative pairs per seed of this folder, "
        "assumed to hold for new seeds.");
  }
}

void ReportWriter::variantTables(const ScenarioAnalysis& sa) {
  Table a;
  a.header = {"variant",
              "layer",
              "policy",
              "runs",
              "goals",
              "reached",
              "aborted [95% CI]",
              "errors",
              "recoveries",
              "collisions (goals)"};
  a.right = {false, false, false, true, true, true, true, true, true, true};
  Table b;
  b.header = {"variant",
              "path / straight",
              "path / optimum",
              "time to goal [s]",
              "false clears",
              "hidden-rock contacts",
              "min clearance [m]: min / median",
              "RTF: overall / slowest"};
  b.right = {false, true, true, true, true, true, true, true};
  const auto mi = [](const Distribution& d, int dec) { return fmtMedianIqr(d.n, d.median, d.q1, d.q3, dec); };
  for (const auto& v : sa.variants) {
    const std::string name = v.variant + (v.variant == sa.baseline ? " (baseline)" : "");
    a.rows.push_back(
        {name, v.layer ? "on" : "off", v.clearing_policy ? records::toString(*v.clearing_policy) : kMissing,
         std::to_string(v.runs), std::to_string(v.goals), fmtRate(v.succeeded, v.goals),
         v.goals ? fmtPct(static_cast<double>(v.aborted) / v.goals) + " " + fmtInterval(v.aborted_ci, 1, true)
                 : kMissing,
         std::to_string(v.errors), std::to_string(v.recoveries),
         std::to_string(v.collisions) + " (" + std::to_string(v.goals_with_collision) + ")"});
    const auto& mc = v.metric("min_clearance");
    b.rows.push_back({name, mi(v.metric("path_ratio"), 3), mi(v.metric("optimal_ratio"), 3),
                      mi(v.metric("time_to_goal"), 1), std::to_string(v.false_clears),
                      std::to_string(v.hidden_rock_contacts),
                      mc.n ? fmt(mc.min, 2) + " / " + fmt(mc.median, 2) : kMissing,
                      fmt(v.rtf, 1) + " / " + fmt(v.rtf_min, 1)});
  }
  doc.table(a);
  doc.table(b);
  doc.note(
      "Path ratios and time to goal: median [first, third quartile] over the goals the variant reached. " +
      kRatioBelowOne);
  for (const auto& v : sa.variants) {
    if (v.errors > 0)
      doc.note(v.variant + ": " + std::to_string(v.errors) + " records are errors (runs that did not run): " +
               join(v.error_messages, "; ") + ". They are left out of every rate and test.");
  }
}

void ReportWriter::pairedTable(const ScenarioAnalysis& sa) {
  for (const auto& c : sa.comparisons) {
    doc.heading(4, c.second + " vs " + c.first);
    Table t;
    t.header = {"metric", "pairs", c.first + ": median", c.second + ": median", "Δ median", "95% CI of Δ",
                "p",      "test"};
    t.right = {false, true, true, true, true, true, true, false};
    const auto& o2 = c.outcome;
    t.rows.push_back({"goal reached", std::to_string(o2.pairs),
                      std::to_string(o2.both_succeeded + o2.only_first) + " reached",
                      std::to_string(o2.both_succeeded + o2.only_second) + " reached", kMissing, kMissing,
                      p(o2.p, o2.note),
                      "McNemar exact; discordant: " + std::to_string(o2.only_first) + " only " + c.first +
                          ", " + std::to_string(o2.only_second) + " only " + c.second});
    const auto& defs = pairedMetrics();
    for (std::size_t i = 0; i < defs.size(); ++i) {
      const auto& m = c.metrics[i];
      const int dec = std::string(defs[i].unit) == "s" ? 1 : 3;
      const std::string label =
          std::string(defs[i].label) + (*defs[i].unit ? " [" + std::string(defs[i].unit) + "]" : "");
      t.rows.push_back({label, std::to_string(m.pairs), fmt(m.first_median, dec), fmt(m.second_median, dec),
                        fmtSigned(m.median_diff, dec), m.diff_ci ? fmtInterval(*m.diff_ci, dec) : kMissing,
                        p(m.p, m.note),
                        m.p ? std::string(m.exact ? "Wilcoxon exact" : "Wilcoxon normal approx.") +
                                  ", n = " + std::to_string(m.nonzero)
                            : kMissing});
    }
    doc.table(t);
    if (c.unpaired > 0)
      doc.note(
          std::to_string(c.unpaired) +
          " goal records have no partner in the other arm (an error, or a run missing from a partial suite) "
          "and are left out of the paired tests.");
  }
}

void ReportWriter::abortTable(const ScenarioAnalysis& sa) {
  std::set<std::string> reasons;
  for (const auto& v : sa.variants) {
    for (const auto& [r, n] : v.abort_reasons) reasons.insert(r);
  }
  std::vector<std::string> kinds_text;
  for (const auto& v : sa.variants) {
    std::vector<std::string> parts;
    for (const auto& [k, n] : v.collision_kinds) parts.push_back(k + " " + std::to_string(n));
    if (!parts.empty()) kinds_text.push_back(v.variant + ": " + join(parts));
  }
  if (reasons.empty() && kinds_text.empty()) {
    doc.paragraph("No goal was aborted and no collision happened.");
    return;
  }
  if (!reasons.empty()) {
    Table t;
    t.header = {"abort reason"};
    t.right = {false};
    for (const auto& v : sa.variants) {
      t.header.push_back(v.variant);
      t.right.push_back(true);
    }
    for (const auto& r : reasons) {
      std::vector<std::string> row = {code(r)};
      for (const auto& v : sa.variants) {
        const auto it = v.abort_reasons.find(r);
        row.push_back(std::to_string(it == v.abort_reasons.end() ? 0 : it->second));
      }
      t.rows.push_back(row);
    }
    doc.table(t);
  }
  if (!kinds_text.empty()) doc.paragraph("Collisions by object kind: " + join(kinds_text, "; ") + ".");
}

//! The seeds that have records for every variant of the scenario, in order.
std::vector<std::uint64_t> commonSeeds(const ResultSet& rs, const ScenarioAnalysis& sa) {
  std::map<std::uint64_t, std::set<std::string>> seen;
  for (const auto& r : rs.records) {
    if (r.scenario == sa.name && r.outcome != records::Outcome::kError) seen[r.seed].insert(r.variant);
  }
  std::vector<std::uint64_t> out;
  for (const auto& [seed, vars] : seen) {
    if (vars.size() == sa.variants.size()) out.push_back(seed);
  }
  return out;
}

std::vector<WorldPoints> segmentsOf(const std::map<int, WorldPoints>& by_goal) {
  std::vector<WorldPoints> out;
  for (const auto& [g, pts] : by_goal) out.push_back(pts);
  return out;
}

//! The one moment at which the costmap panels of every variant of `seed` are shown (the rule of
//! records::MomentIndex): the last common moment before the first variant touched vegetation, or,
//! when none did, the last moment every run reached. nullopt when a run folder has no moments/
//! (written before they existed): then each panel shows its run's final costmaps.
struct PanelMoment {
  double t = 0.0;   //!< [s] sim time
  std::string why;  //!< for the caption
};
std::optional<PanelMoment> panelMoment(const ResultSet& rs, const ScenarioAnalysis& sa, std::uint64_t seed) {
  std::optional<std::set<double>> common;
  std::optional<double> first_vegetation;
  std::string first_variant;
  for (const auto& v : sa.variants) {
    const fs::path index = fs::path(rs.runDir(sa.name, seed, v.variant)) / records::kMomentIndex;
    if (!fs::exists(index)) return std::nullopt;
    const auto m = records::parseMomentsJson(readFile(index.string()), index.string());
    std::set<double> times(m.times.begin(), m.times.end());
    if (!common) {
      common = times;
    } else {
      std::set<double> both;
      for (double t : *common) {
        if (times.count(t)) both.insert(t);
      }
      common = both;
    }
    if (m.first_vegetation && (!first_vegetation || *m.first_vegetation < *first_vegetation)) {
      first_vegetation = m.first_vegetation;
      first_variant = v.variant;
    }
  }
  if (!common || common->empty()) return std::nullopt;
  if (first_vegetation) {
    auto it = common->upper_bound(*first_vegetation);
    if (it != common->begin()) --it;
    // t = 0 shows costmaps no sensor has spoken to yet: then the first moment after the contact.
    if (*it == 0.0 && std::next(it) != common->end()) {
      ++it;
      return PanelMoment{*it, "the first common moment after the first variant (" + first_variant +
                                  ") touched the grass at t = " + fmt(*first_vegetation, 1) + " s"};
    }
    return PanelMoment{*it, "the last common moment before the first variant (" + first_variant +
                                ") touched the grass at t = " + fmt(*first_vegetation, 1) + " s"};
  }
  return PanelMoment{*common->rbegin(),
                     "the last moment every variant's run reached (no variant touched "
                     "vegetation)"};
}

void ReportWriter::mapFigures(const ScenarioAnalysis& sa) {
  const auto seeds = commonSeeds(rs, sa);
  const std::string stem = "report_figures/" + fileSafe(sa.name);
  const bool is_static = sa.mode == records::RunMode::kStatic;
  // The first seed whose every variant left its artefacts: the top-down map of the baseline's
  // folder (the world is the same for all variants of a seed) and each variant's costmap.
  std::optional<std::uint64_t> seed;
  for (auto s : seeds) {
    if (o.maps_seed && s != *o.maps_seed) continue;
    bool ok = fs::exists(fs::path(rs.runDir(sa.name, s, sa.baseline)) / "topdown.png");
    for (const auto& v : sa.variants) ok = ok && fs::is_directory(rs.runDir(sa.name, s, v.variant));
    if (ok) {
      seed = s;
      break;
    }
  }
  if (!seed && o.maps_seed) {
    leftOut(sa.name + " maps", "seed " + std::to_string(*o.maps_seed) +
                                   " (--maps-seed) has no records or no run folders of every variant here");
    return;
  }
  if (!seed) {
    leftOut(sa.name + " maps", seeds.empty()
                                   ? "no seed has records of every variant"
                                   : "no seed has the run folders of every variant with topdown.png");
    return;
  }
  // Markers from the baseline's records of this seed.
  std::vector<WorldMarker> markers;
  for (const auto& r : rs.records) {
    if (r.scenario != sa.name || r.seed != *seed || r.variant != sa.baseline) continue;
    if (r.goal_index == 0) markers.push_back({r.start_x, r.start_y, "S"});
    markers.push_back({r.goal_x, r.goal_y, std::to_string(r.goal_index + 1)});
  }
  try {
    const auto map = readGeoImage(
        (fs::path(rs.runDir(sa.name, *seed, sa.baseline)) / records::run_file::kTopDown).string());
    std::vector<WorldPath> paths;
    std::vector<CostmapPanel> local, global;
    // Static runs all stand for the same duration: their final costmaps are one common moment.
    const std::optional<PanelMoment> moment = is_static ? std::nullopt : panelMoment(rs, sa, *seed);
    const std::string moment_file[2] = {
        moment ? records::momentPngPath("local", moment->t) : records::run_file::kLocalCostmap,
        moment ? records::momentPngPath("global", moment->t) : records::run_file::kGlobalCostmap};
    char letter = 'a';
    for (const auto& v : sa.variants) {
      const fs::path dir = rs.runDir(sa.name, *seed, v.variant);
      const auto driven = records::readTrajectory((dir / records::run_file::kTrajectory).string());
      const auto plans = records::readPlans((dir / records::run_file::kPlan).string());
      if (!driven.empty())
        paths.push_back({v.variant + ": driven", colours[v.variant], segmentsOf(driven), false});
      if (!plans.empty())
        paths.push_back({v.variant + ": first plan", colours[v.variant], segmentsOf(plans), true});
      const std::string title = std::string("(") + letter++ + ") " + v.variant;
      for (auto [file, panels] :
           {std::make_pair(moment_file[0], &local), std::make_pair(moment_file[1], &global)}) {
        if (const auto cm = readGeoImage((dir / file).string())) {
          CostmapPanel panel{title, *cm, {}, markers};
          // The plan is drawn over the driven path, which often runs right beneath it.
          if (!driven.empty())
            panel.paths.push_back({"driven path", kDrivenWhite, segmentsOf(driven), false});
          if (!plans.empty())
            panel.paths.push_back({"first global plan", kPlanGreen, segmentsOf(plans), true});
          panels->push_back(std::move(panel));
        }
      }
    }
    if (map) {
      addFigure({stem + "_topdown.png", sa.name + ": top-down map with the paths of every variant",
                 sa.name + ", seed " + std::to_string(*seed) + ": the world from above with " +
                     (is_static ? "the first global plan (dashed) of each variant"
                                : "each variant's driven path "
                                  "(solid) and first global "
                                  "plan (dashed)") +
                     "; S start, numbers goals.",
                 topDownFigure(sa.name + " (seed " + std::to_string(*seed) + ")", *map, paths, markers)});
    } else {
      leftOut(sa.name + " top-down map", "topdown.json missing beside topdown.png");
    }
    const std::string when =
        moment ? "at sim time t = " + fmt(moment->t, 0) + " s, " + moment->why +
                     " (the same moment in every panel)"
        : is_static
            ? "after the robot stood at its start pose for the scenario's duration (the same in every panel)"
            : "at the end of its run (these run folders have no moments/)";
    if (local.size() == sa.variants.size()) {
      addFigure({stem + "_costmap_local.png", sa.name + ": local costmaps side by side",
                 sa.name + ", seed " + std::to_string(*seed) + ": the local costmap of each variant " + when +
                     ", in RViz's palette, side by side as in the paper's Fig. 8.",
                 costmapFigure(sa.name + ": local costmaps (seed " + std::to_string(*seed) + ")", local)});
    } else {
      leftOut(sa.name + " local costmaps",
              moment_file[0] + " or its .json missing for a variant of seed " + std::to_string(*seed));
    }
    if (global.size() == sa.variants.size()) {
      addFigure(
          {stem + "_costmap_global.png", sa.name + ": global costmaps side by side",
           sa.name + ", seed " + std::to_string(*seed) + ": the global costmap of each variant " + when + ".",
           costmapFigure(sa.name + ": global costmaps (seed " + std::to_string(*seed) + ")", global)});
    }
  } catch (const std::exception& e) {
    leftOut(sa.name + " maps", e.what());
  }
}

void ReportWriter::sweep(const ScenarioAnalysis& sa) {
  // A segmenter sweep: at least two variants with the layer on that saw segmented frames and whose
  // resolved `pipeline:` sections differ.
  const auto seeds = commonSeeds(rs, sa);
  if (seeds.empty()) return;
  std::vector<const VariantSummary*> arms;
  std::vector<std::map<std::string, std::string>> settings;
  for (const auto& v : sa.variants) {
    if (!v.layer || v.segmentation.frames == 0) continue;
    std::map<std::string, std::string> flat;
    try {
      flat = flattenYamlSection(
          (fs::path(rs.runDir(sa.name, seeds.front(), v.variant)) / records::run_file::kScenario).string(),
          "pipeline");
    } catch (const UserError& e) {
      if (warnings) warnings->push_back(e.what());
    }
    arms.push_back(&v);
    settings.push_back(std::move(flat));
  }
  std::set<std::string> differing;
  for (std::size_t i = 1; i < settings.size(); ++i) {
    std::set<std::string> keys;
    for (const auto& [k, v] : settings[0]) keys.insert(k);
    for (const auto& [k, v] : settings[i]) keys.insert(k);
    for (const auto& k : keys) {
      const auto a = settings[0].find(k), b = settings[i].find(k);
      if (a == settings[0].end() || b == settings[i].end() || a->second != b->second) differing.insert(k);
    }
  }
  if (arms.size() < 2 || differing.empty()) return;

  // The undegraded arm: the one that sets the fewest of the differing keys. Each other arm's
  // family is what it sets differently from that one (e.g. `oracle.miss_rate`).
  const auto setCount = [&](std::size_t i) {
    return std::count_if(differing.begin(), differing.end(),
                         [&](const std::string& k) { return settings[i].count(k) > 0; });
  };
  std::size_t ref = 0;
  for (std::size_t i = 1; i < arms.size(); ++i) {
    if (setCount(i) < setCount(ref)) ref = i;
  }
  const auto outcomeOf = [](const VariantSummary& v) {
    SweepOutcome o;
    o.goals = v.goals;
    o.aborted = v.aborted;
    o.aborted_ci = v.aborted_ci;
    const auto& pr = v.metric("path_ratio");
    if (pr.n) o.path_ratio = pr.median;
    o.false_clears_per_goal = v.goals ? static_cast<double>(v.false_clears) / v.goals : 0.0;
    o.goals_with_collision = v.goals_with_collision;
    o.collision_ci = wilsonInterval(v.goals_with_collision, v.goals);
    return o;
  };
  const auto value = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string("(unset)") : it->second;
  };

  doc.heading(4, "Segmenter sweep");
  doc.paragraph(
      "Each arm below degrades the segmentation in one way (its settings, beside the arm that "
      "degrades nothing, **" +
      arms[ref]->variant +
      "**); recall and precision are the ones each arm measured on the traversable class "
      "(pixels, all frames of all seeds), the navigation columns are per goal of all seeds. "
      "The baseline row has the layer off: no segmentation reaches the costmap.");
  Table t;
  t.header = {"variant", "settings",           "recall (trav.)",      "precision (trav.)",
              "aborted", "path ratio: median", "false clears / goal", "goals with a collision"};
  t.right = {false, false, true, true, true, true, true, true};
  const VariantSummary* base = nullptr;
  for (const auto& v : sa.variants) {
    if (v.variant == sa.baseline && !v.layer) base = &v;
  }
  const auto navColumns = [&](const VariantSummary& v, std::vector<std::string>& row) {
    const auto& pr = v.metric("path_ratio");
    row.push_back(fmtRate(v.aborted, v.goals));
    row.push_back(pr.n ? fmt(pr.median, 3) : kMissing);
    row.push_back(v.goals ? fmt(static_cast<double>(v.false_clears) / v.goals, 2) : kMissing);
    row.push_back(fmtRate(v.goals_with_collision, v.goals));
  };
  if (base) {
    std::vector<std::string> row = {base->variant + " (baseline)", "layer off", kMissing, kMissing};
    navColumns(*base, row);
    t.rows.push_back(std::move(row));
  }
  std::vector<SweepPoint> points;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const auto& v = *arms[i];
    std::vector<std::string> kv, family, level;
    for (const auto& k : differing) {
      kv.push_back(k + "=" + value(settings[i], k));
      if (i != ref && value(settings[i], k) != value(settings[ref], k)) {
        family.push_back(k);
        level.push_back(value(settings[i], k));
      }
    }
    const auto scores = segmentationScores(v.segmentation);
    std::vector<std::string> row = {v.variant, code(join(kv)), fmt(scores.recall[1], 3),
                                    fmt(scores.precision[1], 3)};
    navColumns(v, row);
    t.rows.push_back(std::move(row));
    if (scores.recall[1] && scores.precision[1]) {
      points.push_back(
          {v.variant, join(family), join(level), *scores.recall[1], *scores.precision[1], outcomeOf(v)});
    }
  }
  doc.table(t);
  if (points.size() >= 2) {
    std::optional<SweepOutcome> base_outcome;
    if (base) base_outcome = outcomeOf(*base);
    addFigure({"report_figures/" + fileSafe(sa.name) + "_sweep.png",
               sa.name + ": navigation against measured segmentation",
               sa.name +
                   ": aborted-goal rate and goals with a collision (Wilson 95% intervals), median path ratio "
                   "and false clears per goal of each segmenter setting against the recall and precision it "
                   "measured on the traversable class (pixels, all frames of all seeds). A family's points "
                   "are joined and labelled with its setting on the axis it moves; the open circle is the "
                   "undegraded arm, the dashed line the baseline with the layer off.",
               sweepFigure(sa.name + ": segmenter sweep", points, base ? base->variant : std::string(),
                           base_outcome)});
  }
}

void ReportWriter::scenario(const ScenarioAnalysis& sa) {
  doc.heading(2, "Scenario " + sa.name);
  doc.paragraph("Mode `" + (sa.mode ? std::string(records::toString(*sa.mode)) : std::string("?")) +
                "`, baseline **" + sa.baseline + "**.");
  doc.heading(3, "Per variant");
  variantTables(sa);
  if (!sa.comparisons.empty()) {
    doc.heading(3, "Paired on (seed, goal) against the baseline");
    pairedTable(sa);
  }
  doc.heading(3, "Aborts and collisions");
  abortTable(sa);
  localisation(sa);
  sweep(sa);
  doc.heading(3, "Maps");
  mapFigures(sa);
}

void ReportWriter::localisation(const ScenarioAnalysis& sa) {
  struct Tally {
    std::set<std::string> modes;
    int goals = 0, collisions_lost = 0, false_clears_lost = 0;
    double sum_mean_xy = 0, max_xy = 0, sum_mean_yaw = 0, max_yaw = 0, threshold = 0;
  };
  std::map<std::string, Tally> by_variant;
  bool estimated = false;
  for (const auto& r : rs.records) {
    if (r.scenario != sa.name || r.outcome == records::Outcome::kError) continue;
    Tally& t = by_variant[r.variant];
    const auto& l = r.localisation;
    t.modes.insert(l.mode);
    estimated = estimated || l.mode != "perfect";
    ++t.goals;
    t.sum_mean_xy += l.mean_xy;
    t.sum_mean_yaw += l.mean_yaw;
    t.max_xy = std::max(t.max_xy, l.max_xy);
    t.max_yaw = std::max(t.max_yaw, l.max_yaw);
    t.threshold = l.lost_threshold;
    t.collisions_lost += l.collisions_while_lost;
    t.false_clears_lost += l.false_clears_while_lost;
  }
  if (!estimated) return;
  doc.heading(3, "Localisation");
  Table t;
  t.header = {"variant",     "localisation",          "error [m]: mean / max",  "yaw error [°]: mean / max",
              "lost at [m]", "collisions while lost", "false clears while lost"};
  t.right = {false, false, true, true, true, true, true};
  double threshold = 0;
  for (const auto& v : sa.variants) {
    const auto it = by_variant.find(v.variant);
    if (it == by_variant.end() || it->second.goals == 0) continue;
    const Tally& a = it->second;
    threshold = a.threshold;
    const double n = a.goals;
    t.rows.push_back({v.variant, join(std::vector<std::string>(a.modes.begin(), a.modes.end())),
                      fmt(a.sum_mean_xy / n, 3) + " / " + fmt(a.max_xy, 3),
                      fmt(a.sum_mean_yaw / n * 180.0 / M_PI, 2) + " / " + fmt(a.max_yaw * 180.0 / M_PI, 2),
                      fmt(a.threshold, 2), std::to_string(a.collisions_lost),
                      std::to_string(a.false_clears_lost)});
  }
  doc.table(t);
  doc.note(
      "The estimate (map → odom → base_link) against the ground truth, sampled every control period; mean: "
      "the "
      "mean over goals of each goal's mean. Lost: translation error above the global costmap's "
      "inflation_radius, the margin beyond which the costmap no longer keeps the robot off what it saw.");
  // Error over time, one seed (--maps-seed, else the first), every variant.
  auto seeds = commonSeeds(rs, sa);
  if (o.maps_seed) {
    if (std::find(seeds.begin(), seeds.end(), *o.maps_seed) == seeds.end()) return;
    seeds = {*o.maps_seed};
  }
  if (seeds.empty()) return;
  std::vector<LineSeries> series;
  for (const auto& v : sa.variants) {
    const fs::path dir = rs.runDir(sa.name, seeds.front(), v.variant);
    auto points = records::readLocalisationError((dir / records::run_file::kTrajectory).string());
    if (!points.empty()) series.push_back({v.variant, colours[v.variant], std::move(points)});
  }
  if (series.empty()) {
    leftOut(sa.name + " localisation error",
            "trajectory.csv without loc_error for seed " + std::to_string(seeds.front()));
    return;
  }
  const std::string seed = std::to_string(seeds.front());
  addFigure({"report_figures/" + fileSafe(sa.name) + "_localisation.png",
             sa.name + ": localisation error over time, seed " + seed,
             sa.name + ", seed " + seed +
                 ": distance between the robot's estimate and its true position over the run, per variant; "
                 "dashed: the inflation radius.",
             lineChart(sa.name + ": localisation error (seed " + seed + ")", "sim time [s]",
                       "position error [m]", series, threshold, "inflation_radius")});
}

//! The segmenter of the variant's runs (their perception.json): the first finished run's name
//! and identity, and for an external one its wall time per frame over every run (frames pooled).
SegmenterInfo segmenterOf(const ResultSet& rs, const std::string& scenario, const std::string& variant) {
  SegmenterInfo out;
  std::set<std::uint64_t> seeds;
  double wall_total_ms = 0.0;
  for (const auto& r : rs.records) {
    if (r.scenario != scenario || r.variant != variant || r.outcome == records::Outcome::kError) continue;
    if (!seeds.insert(r.seed).second) continue;  // one perception.json per run, not per goal
    const SegmenterInfo info = readSegmenterInfo(
        (fs::path(rs.runDir(scenario, r.seed, variant)) / records::run_file::kPerception).string());
    if (out.name.empty()) {
      out.name = info.name;
      out.identity = info.identity;
    }
    if (!info.external) continue;
    if (!out.external) out.external = SegmenterInfo::External{info.external->latency_s, 0.0, 0.0, 0};
    out.external->frames += info.external->frames;
    out.external->wall_max_ms = std::max(out.external->wall_max_ms, info.external->wall_max_ms);
    wall_total_ms += info.external->wall_mean_ms * static_cast<double>(info.external->frames);
  }
  if (out.external && out.external->frames > 0)
    out.external->wall_mean_ms = wall_total_ms / static_cast<double>(out.external->frames);
  return out;
}

void ReportWriter::segmentation() {
  doc.heading(2, "Segmentation against the paper's Table I");
  // Instance level, Table I's own measure: the counts of every goal of every seed pooled, then
  // Ultralytics' ap_per_class (common/detection_metrics.hpp).
  Table inst;
  inst.header = {"source",          "segmenter",    "frames",  "instances (truth)",    "predictions",
                 "precision (all)", "recall (all)", "mAP@0.5", "mAP@0.5: traversable", "mAP@0.5: obstacle",
                 "mAP@0.5:0.95"};
  inst.right = {false, false, true, true, true, true, true, true, true, true, true};
  Table px;
  px.header = {"source",
               "frames",
               "precision (mean of classes)",
               "recall (mean of classes)",
               "precision: traversable",
               "recall: traversable",
               "IoU: traversable"};
  px.right = {false, true, true, true, true, true, true};
  Table seg;
  seg.header = {"source",
                "segmenter (model files, SHA-256)",
                "simulated latency [ms]",
                "wall time per frame: mean [ms]",
                "max [ms]",
                "frames"};
  seg.right = {false, false, true, true, true, true};
  const auto num = [](double v) {
    return fmt(std::isfinite(v) ? std::optional<double>(v) : std::nullopt, 3);
  };
  const auto classAp = [&](const DetectionSummary& d, std::size_t k) {
    return k < d.classes.size() ? num(d.classes[k].ap50) : std::string(kMissing);
  };
  for (const auto& sa : an.scenarios) {
    for (const auto& v : sa.variants) {
      if (v.segmentation.frames == 0) continue;
      const std::string source = sa.name + " / " + v.variant;
      const auto s = segmentationScores(v.segmentation);
      px.rows.push_back({source, std::to_string(s.frames), fmt(s.mean_precision, 3), fmt(s.mean_recall, 3),
                         fmt(s.precision[1], 3), fmt(s.recall[1], 3), fmt(s.iou[1], 3)});
      const DetectionSummary d = ob::summarise(v.segmentation.instances);
      const SegmenterInfo info = segmenterOf(rs, sa.name, v.variant);
      if (!info.identity.empty() && info.identity != "oracle") {
        const auto ms = [](double v_ms) { return fmt(std::optional<double>(v_ms), 1); };
        seg.rows.push_back({source, info.identity,
                            info.external ? ms(info.external->latency_s * 1e3) : kMissing,
                            info.external ? ms(info.external->wall_mean_ms) : kMissing,
                            info.external ? ms(info.external->wall_max_ms) : kMissing,
                            info.external ? std::to_string(info.external->frames) : kMissing});
      }
      std::string segmenter = info.name;
      if (d.scores_constant) segmenter += segmenter.empty() ? "scores constant" : " (scores constant)";
      inst.rows.push_back({source, segmenter.empty() ? std::string(kMissing) : segmenter,
                           std::to_string(s.frames), std::to_string(d.all.ground_truth),
                           std::to_string(d.all.predictions), num(d.all.precision), num(d.all.recall),
                           num(d.all.ap50), classAp(d, 1), classAp(d, 0), "not measured"});
    }
  }
  const bool measured = !px.rows.empty();
  for (const auto& r : kPaperRows) {
    inst.rows.push_back({r.what, "yolov8n-seg", kMissing, kMissing, kMissing, fmt(r.precision, 3),
                         fmt(r.recall, 3), fmt(r.map50, 3), kMissing, kMissing, fmt(r.map50_95, 3)});
  }
  if (!measured) doc.paragraph("No run of this suite recorded segmentation counts (no segmented frame).");
  doc.heading(3, "Instance level (Table I's measure)");
  doc.table(inst);
  doc.note(
      "Ours: every segmented frame of every seed against its annotation (docs/perception.md, \"Ground "
      "truth\": one obstacle instance per scene object, one traversable instance per vegetation region). "
      "Predictions are the segmenter's instances (a class image's 8-connected components per class), "
      "matched greedily by confidence to unmatched truth of their class with mask IoU >= 0.5, as COCO does; "
      "precision and recall are read at the confidence that maximises the mean F1 over the classes, "
      "mAP@0.5 is the 101-point area under the precision-recall curve, and \"all\" is the mean over the "
      "classes that have truth, as Ultralytics' val computes them (docs/perception.md, \"Segmentation "
      "metrics\"). \"scores constant\": the back-end gives every instance the same confidence, so its "
      "curve has one point and mAP measures that point only. The paper's rows are YOLOv8n-seg on its own "
      "orchard images: read the rows side by side, not as a pass/fail.");
  if (!seg.rows.empty()) {
    doc.heading(3, "Segmenters");
    doc.table(seg);
    doc.note(
        "Which model each variant ran: the back-end with the SHA-256 of every model file (as sha256sum "
        "prints it; for an external segmenter its command and the `model_files` of the params). The "
        "costmap saw the simulated latency, so the numbers do not depend on this machine; the wall time "
        "is what the segmenter process took per frame here, the round trip included (docs/perception.md, "
        "\"external\").");
  }
  doc.heading(3, "Pixel level");
  doc.table(px);
  doc.note(
      "Pixel counts summed over the same frames against the annotation's classes; precision = TP / (TP + "
      "FP), "
      "recall = TP / (TP + FN) per class (0 obstacle, 1 traversable), and their mean over the two classes. "
      "A segmenter can be exact per pixel and still score low per instance: touching objects merge into "
      "one component, an object seen through grass splits into several.");
}

}  // namespace

Document buildReport(const ResultSet& results, const SuiteAnalysis& analysis, const ReportOptions& options,
                     std::vector<std::string>* warnings) {
  ReportWriter b(results, analysis, options, warnings);
  b.header();
  b.method();
  if (analysis.scenarios.empty()) {
    b.doc.paragraph("The result folder holds no goal record yet.");
    return b.doc;
  }
  b.overview();
  for (const auto& sa : analysis.scenarios) b.scenario(sa);
  b.segmentation();
  return b.doc;
}

ReportOutput writeDocument(const Document& doc, const std::string& out_dir, const std::string& stem,
                           const std::string& title, bool svg) {
  ReportOutput out;
  const fs::path dir(out_dir);
  std::set<fs::path> figure_dirs, written;
  for (const auto& f : doc.figures()) {
    const fs::path p = dir / f.file;
    writeFileAtomic(p.string(), std::string(f.png.begin(), f.png.end()));
    out.figure_paths.push_back(p.string());
    figure_dirs.insert(p.parent_path());
    written.insert(p.lexically_normal());
    if (svg && !f.svg.empty()) {
      const fs::path q = fs::path(p).replace_extension(".svg");
      writeFileAtomic(q.string(), f.svg);
      out.svg_paths.push_back(q.string());
      written.insert(q.lexically_normal());
    }
  }
  // Figures of an earlier report that this one no longer has would be mistaken for current ones.
  for (const auto& d : figure_dirs) {
    for (const auto& e : fs::directory_iterator(d)) {
      const auto ext = e.path().extension();
      if ((ext == ".png" || ext == ".svg") && !written.count(e.path().lexically_normal()))
        fs::remove(e.path());
    }
  }
  out.markdown_path = (dir / (stem + ".md")).string();
  out.html_path = (dir / (stem + ".html")).string();
  writeFileAtomic(out.markdown_path, doc.markdown());
  writeFileAtomic(out.html_path, doc.html(title));
  return out;
}

ReportOutput writeReport(const std::string& results_dir, const ReportOptions& options) {
  const ResultSet rs = loadResultSet(results_dir);
  AnalysisOptions ao;
  ao.baseline = options.baseline;
  ao.resamples = options.resamples;
  const SuiteAnalysis an = analyse(rs, ao);
  if (!options.baseline.empty()) {
    const bool found = std::any_of(an.scenarios.begin(), an.scenarios.end(),
                                   [&](const ScenarioAnalysis& s) { return s.baseline == options.baseline; });
    if (!found)
      throw UserError("--baseline: no scenario of " + results_dir + " has a variant \"" + options.baseline +
                      "\"");
  }
  if (options.maps_seed) {
    const bool found = std::any_of(rs.records.begin(), rs.records.end(),
                                   [&](const GoalRecord& r) { return r.seed == *options.maps_seed; });
    if (!found)
      throw UserError("--maps-seed: expected a seed with records in " + results_dir + ", got " +
                      std::to_string(*options.maps_seed));
  }
  std::vector<std::string> warnings;
  const Document doc = buildReport(rs, an, options, &warnings);
  ReportOutput out = writeDocument(doc, options.out_dir.empty() ? results_dir : options.out_dir, "report",
                                   "orchard-bench report: " + rs.manifest.suite, options.svg);
  out.warnings = std::move(warnings);
  return out;
}

}  // namespace ob::report
