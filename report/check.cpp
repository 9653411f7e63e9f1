#include "report/check.hpp"

#include <fnmatch.h>

#include <cstdio>

#include "common/yaml_params.hpp"

namespace ob::report {
namespace {

const std::vector<std::string> kRuleKeys = {"scenario", "variant", "layer", "clearing_policy",
                                            "metric",   "min",     "max"};

bool globMatch(const std::string& pattern, const std::string& name) {
  return ::fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::string number(double v) {
  // Shortest text that reads back as the same bound: 0.1, 30, 0.333.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string ThresholdRule::boundText() const {
  if (min && max) return number(*min) + " <= " + metric + " <= " + number(*max);
  if (min) return metric + " >= " + number(*min);
  return metric + " <= " + number(max.value_or(0));
}

std::string ThresholdRule::selectorText() const {
  std::string s = "scenario \"" + scenario + "\", variant \"" + variant + "\"";
  if (layer) s += std::string(", layer ") + (*layer ? "on" : "off");
  if (clearing_policy) s += ", clearing_policy " + std::string(records::toString(*clearing_policy));
  return s;
}

Thresholds loadThresholds(const std::string& path) {
  Thresholds t;
  t.path = path;
  const YamlParams root = YamlParams::loadFile(path);
  if (!root.node().IsMap()) root.failHere("expected a mapping with a list `checks:`");
  root.markUsed("checks");
  root.rejectUnknownKeys();
  std::vector<std::string> metrics;
  for (const auto& [name, what] : summaryMetricNames()) metrics.push_back(name);
  if (!root.has("checks")) root.fail("checks", "a list of checks (metric, min and/or max, selectors)");
  const auto list = root.childList("checks");
  if (list.empty()) root.fail("checks", "a non-empty list of checks");
  for (const auto& item : list) {
    // Unknown keys first: a misspelt `max:` is the likely reason for any later complaint.
    for (const auto& k : kRuleKeys) item.markUsed(k);
    item.rejectUnknownKeys();
    ThresholdRule r;
    r.where = item.file() + ":" + std::to_string(item.line());
    r.metric = item.getChoice("metric", "", metrics);  // absent: "expected one of: ..."
    r.scenario = item.get<std::string>("scenario", "*");
    r.variant = item.get<std::string>("variant", "*");
    if (item.has("layer")) r.layer = item.get<bool>("layer", true);
    if (item.has("clearing_policy")) {
      r.clearing_policy =
          records::parseClearingPolicy(item.getChoice("clearing_policy", "", records::clearingPolicyNames()));
    }
    if (item.has("min")) r.min = item.get<double>("min", 0.0);
    if (item.has("max")) r.max = item.get<double>("max", 0.0);
    if (!r.min && !r.max) item.failHere("expected `min:`, `max:` or both");
    if (r.min && r.max && *r.min > *r.max) item.fail("max", "a value >= min (" + number(*r.min) + ")");
    t.rules.push_back(std::move(r));
  }
  return t;
}

std::string CheckOutcome::summaryLine() const {
  if (violations.empty()) return "all " + std::to_string(checks) + " checks passed";
  return std::to_string(violations.size()) + " of " + std::to_string(checks) + " checks failed";
}

CheckOutcome runChecks(const SuiteAnalysis& analysis, const Thresholds& thresholds) {
  CheckOutcome out;
  for (const auto& rule : thresholds.rules) {
    int matched = 0;
    for (const auto& sa : analysis.scenarios) {
      if (!globMatch(rule.scenario, sa.name)) continue;
      for (const auto& v : sa.variants) {
        if (!globMatch(rule.variant, v.variant)) continue;
        if (rule.layer && v.layer != *rule.layer) continue;
        if (rule.clearing_policy && v.clearing_policy != *rule.clearing_policy) continue;
        ++matched;
        ++out.checks;
        const auto value = summaryMetric(v, rule.metric);
        const std::string who = "FAIL " + sa.name + " / " + v.variant + ": ";
        const std::string where = " [" + rule.where + "]";
        if (!value) {
          out.violations.push_back(who + rule.metric + " has no value (" + std::to_string(v.goals) +
                                   " goals, " + std::to_string(v.succeeded) + " reached, " +
                                   std::to_string(v.errors) + " errors); expected " + rule.boundText() +
                                   where);
          continue;
        }
        const bool low = rule.min && *value < *rule.min;
        const bool high = rule.max && *value > *rule.max;
        if (low || high) {
          out.violations.push_back(who + rule.metric + " = " + number(*value) + ", expected " +
                                   rule.boundText() + where);
        }
      }
    }
    if (matched == 0) {
      ++out.checks;
      out.violations.push_back("FAIL " + rule.where + ": no scenario / variant matches " +
                               rule.selectorText() + " (check " + rule.boundText() + ")");
    }
  }
  return out;
}

CheckOutcome checkResults(const std::string& results_dir, const Thresholds& thresholds) {
  AnalysisOptions o;
  o.compare_variants = false;
  return runChecks(analyse(loadResultSet(results_dir), o), thresholds);
}

}  // namespace ob::report
