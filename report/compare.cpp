#include "report/compare.hpp"

#include <algorithm>

#include "report/analysis.hpp"
#include "report/format.hpp"

namespace ob::report {
namespace {

struct Arm {
  std::string scenario, variant;
  VariantSummary a, b;
  PairedComparison paired;
};

std::string code(const std::string& s) { return s.empty() ? kMissing : "`" + s + "`"; }

std::string folderText(const ResultSet& r) {
  return code(r.dir) + ": suite " + (r.manifest.suite.empty() ? "?" : r.manifest.suite) + ", revision " +
         code(r.manifest.git_revision) + ", " + std::to_string(r.records.size()) + " goal records";
}

std::vector<std::string> unionOf(const std::vector<std::string>& first,
                                 const std::vector<std::string>& second) {
  std::vector<std::string> out = first;
  for (const auto& s : second) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

//! The (scenario, variant) arms present in both folders, each paired between them; every scenario
//! or variant found in only one folder, and every scenario file that changed, becomes a note.
std::vector<Arm> pairArms(const ResultSet& a, const ResultSet& b, const CompareOptions& o,
                          std::vector<std::string>& notes) {
  AnalysisOptions ao;
  std::vector<Arm> arms;
  const auto sa = a.scenarioNames(), sb = b.scenarioNames();
  for (const auto& scen : unionOf(sa, sb)) {
    if (!contains(sa, scen) || !contains(sb, scen)) {
      notes.push_back("scenario " + scen + " is only in " + (contains(sa, scen) ? "A" : "B") +
                      ": not compared");
      continue;
    }
    const ScenarioInfo* ia = a.scenario(scen);
    const ScenarioInfo* ib = b.scenario(scen);
    if (ia && ib && ia->hash != ib->hash) {
      notes.push_back("scenario " + scen + ": the scenario file changed between A and B (hash " + ia->hash +
                      " → " + ib->hash + "), so differences are not only the code's");
    }
    const auto va = a.variantNames(scen), vb = b.variantNames(scen);
    for (const auto& var : unionOf(va, vb)) {
      if (!contains(va, var) || !contains(vb, var)) {
        notes.push_back(scen + " / " + var + " is only in " + (contains(va, var) ? "A" : "B") +
                        ": not compared");
        continue;
      }
      Arm arm;
      arm.scenario = scen;
      arm.variant = var;
      const auto ra = recordsOf(a, scen, var), rb = recordsOf(b, scen, var);
      arm.a = summarise(ra);
      arm.b = summarise(rb);
      arm.paired = comparePaired(ra, rb, ao.bootstrap_seed, "compare/" + scen + "/" + var, o.resamples);
      arms.push_back(std::move(arm));
    }
  }
  return arms;
}

//! Counts the paired tests that gave a p-value into res.tests and lists those below alpha in
//! res.changes, in the order of the arms and, within one, goal reached first, then the metrics.
void flagChanges(const std::vector<Arm>& arms, const CompareOptions& o, CompareResult& res) {
  for (const auto& arm : arms) {
    const std::string who = arm.scenario + " / " + arm.variant + ": ";
    const auto& oc = arm.paired.outcome;
    if (oc.p) {
      ++res.tests;
      if (*oc.p < o.alpha) {
        res.changes.push_back({arm.scenario, arm.variant, "goal reached",
                               who + "goals reached " + fmtRate(arm.a.succeeded, arm.a.goals) + " → " +
                                   fmtRate(arm.b.succeeded, arm.b.goals) + ", McNemar exact " +
                                   pClause(*oc.p)});
      }
    }
    for (const auto& def : pairedMetrics()) {
      const auto& m = arm.paired.metric(def.name);
      if (!m.p) continue;
      ++res.tests;
      if (*m.p < o.alpha) {
        const int dec = std::string(def.unit) == "s" ? 1 : 3;
        res.changes.push_back({arm.scenario, arm.variant, def.name,
                               who + def.label + " median " + fmt(m.first_median, dec) + " → " +
                                   fmt(m.second_median, dec) + " (Δ " + fmtSigned(m.median_diff, dec) +
                                   (m.diff_ci ? " " + fmtInterval(*m.diff_ci, dec) : "") +
                                   "), Wilcoxon signed-rank " + pClause(*m.p)});
      }
    }
  }
}

//! The title, both folders, the method in four bullets and the notes.
void writeHeader(Document& d, const ResultSet& a, const ResultSet& b, const CompareOptions& o,
                 const CompareResult& res) {
  d.heading(1, "orchard-bench compare: B against A");
  d.keyValues({{"A", folderText(a)},
               {"B", folderText(b)},
               {"A command", code(a.manifest.command)},
               {"B command", code(b.manifest.command)},
               {"machines", (a.manifest.machine.empty() ? kMissing : a.manifest.machine) + " / " +
                                (b.manifest.machine.empty() ? kMissing : b.manifest.machine)},
               {"compare", code(o.command_line)}});
  d.bullets({
      "Goals are paired on (scenario, seed, variant, goal index) between the folders: the same world and "
      "sensor "
      "noise, so each difference is B − A.",
      "Goal reached: McNemar's exact test on the paired outcomes. Paired metrics: Wilcoxon signed-rank test, "
      "and "
      "a percentile bootstrap 95% interval of the median difference (" +
          std::to_string(o.resamples) + " resamples, fixed seed).",
      "A change is **flagged** when its two-sided p < α = " + fmt(o.alpha, 3) + "; " +
          std::to_string(res.tests) + " tests were run, with no correction for multiplicity. Fewer than " +
          std::to_string(kMinInformativePairs) + " informative pairs: n too small, no test.",
      "Counts (collisions, false clears, hidden-rock contacts, errors) are totals, shown without a test; the "
      "RTF "
      "depends on the machines.",
  });
  for (const auto& n : res.notes) d.note(n + ".");
}

void writeFlaggedChanges(Document& d, const CompareOptions& o, const CompareResult& res) {
  d.heading(2, "Flagged changes");
  if (res.changes.empty()) {
    d.paragraph("No significant change at α = " + fmt(o.alpha, 3) + " (" + std::to_string(res.tests) +
                " paired tests).");
  } else {
    std::vector<std::string> items;
    for (const auto& c : res.changes) items.push_back(c.text);
    d.bullets(items);
  }
}

//! One arm's rows of its scenario's table: goals reached, each paired metric's median, the
//! totals and the RTF, A and B side by side with B − A.
void appendArmRows(Table& t, const Arm& arm, const CompareOptions& o) {
  const auto flag = [&](const std::optional<double>& p) { return p && *p < o.alpha ? "**changed**" : ""; };
  const auto& oc = arm.paired.outcome;
  const std::optional<double> rate_a =
      arm.a.goals ? std::optional<double>(static_cast<double>(arm.a.succeeded) / arm.a.goals) : std::nullopt;
  const std::optional<double> rate_b =
      arm.b.goals ? std::optional<double>(static_cast<double>(arm.b.succeeded) / arm.b.goals) : std::nullopt;
  const std::optional<double> delta =
      rate_a && rate_b ? std::optional<double>(100.0 * (*rate_b - *rate_a)) : std::nullopt;
  t.rows.push_back({arm.variant, "goals reached", std::to_string(oc.pairs),
                    fmtRate(arm.a.succeeded, arm.a.goals), fmtRate(arm.b.succeeded, arm.b.goals),
                    delta ? fmtSigned(delta, 1) + " pp" : kMissing, kMissing,
                    oc.p ? fmtP(*oc.p, o.alpha) : oc.note, flag(oc.p)});
  for (const auto& def : pairedMetrics()) {
    const auto& m = arm.paired.metric(def.name);
    const int dec = std::string(def.unit) == "s" ? 1 : 3;
    const std::string label = std::string(def.label) + (*def.unit ? " [" + std::string(def.unit) + "]" : "");
    t.rows.push_back({"", label + ": median", std::to_string(m.pairs), fmt(m.first_median, dec),
                      fmt(m.second_median, dec), fmtSigned(m.median_diff, dec),
                      m.diff_ci ? fmtInterval(*m.diff_ci, dec) : kMissing, m.p ? fmtP(*m.p, o.alpha) : m.note,
                      flag(m.p)});
  }
  const auto total = [&](const std::string& label, int va, int vb) {
    t.rows.push_back({"", label + ": total", kMissing, std::to_string(va), std::to_string(vb),
                      fmtSigned(static_cast<double>(vb - va), 0), kMissing, kMissing, ""});
  };
  total("collisions", arm.a.collisions, arm.b.collisions);
  total("false clears", arm.a.false_clears, arm.b.false_clears);
  total("hidden-rock contacts", arm.a.hidden_rock_contacts, arm.b.hidden_rock_contacts);
  total("errors", arm.a.errors, arm.b.errors);
  t.rows.push_back({"", "RTF (overall)", kMissing, fmt(arm.a.rtf, 1), fmt(arm.b.rtf, 1),
                    arm.a.rtf && arm.b.rtf ? "×" + fmt(*arm.b.rtf / *arm.a.rtf, 2) : kMissing, kMissing,
                    kMissing, ""});
}

//! One heading and one table per scenario, its arms in the order pairArms found them.
void writeScenarioTables(Document& d, const std::vector<Arm>& arms, const CompareOptions& o) {
  std::string current;
  Table t;
  const auto flush = [&] {
    if (!t.rows.empty()) d.table(t);
    t.rows.clear();
  };
  t.header = {"variant", "metric", "pairs", "A", "B", "Δ (B − A)", "95% CI of Δ", "p", "flag"};
  t.right = {false, false, true, true, true, true, true, true, false};
  for (const auto& arm : arms) {
    if (arm.scenario != current) {
      flush();
      current = arm.scenario;
      d.heading(2, "Scenario " + current);
    }
    appendArmRows(t, arm, o);
  }
  flush();
}

}  // namespace

CompareResult compareResults(const ResultSet& a, const ResultSet& b, const CompareOptions& o) {
  CompareResult res;
  const std::vector<Arm> arms = pairArms(a, b, o, res.notes);
  // Flags first: they are what a reader looks for.
  flagChanges(arms, o, res);
  Document& d = res.doc;
  writeHeader(d, a, b, o, res);
  writeFlaggedChanges(d, o, res);
  writeScenarioTables(d, arms, o);
  if (arms.empty()) d.paragraph("The folders have no (scenario, variant) in common: nothing to compare.");
  return res;
}

}  // namespace ob::report
