#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/analysis.hpp"
#include "report/result_set.hpp"

namespace ob::report {

//! One bound of a thresholds file (docs/report.md, "Thresholds"): every (scenario, variant) the
//! selectors match must have `metric` within [min, max].
struct ThresholdRule {
  std::string scenario = "*";  //!< glob (fnmatch) over scenario names
  std::string variant = "*";   //!< glob over variant names
  std::optional<bool> layer;   //!< only variants with the layer on (true) / off (false)
  std::optional<records::ClearingPolicy> clearing_policy;  //!< only variants with this clearing policy
  std::string metric;                                      //!< one of summaryMetricNames()
  std::optional<double> min, max;                          //!< inclusive; at least one is set
  std::string where;                                       //!< "FILE:LINE" of the rule, for messages

  //! "aborted_rate <= 0.1", "0.9 <= success_rate <= 1"
  std::string boundText() const;
  //! The selectors in words: `scenario "rock*", layer on`.
  std::string selectorText() const;
};

struct Thresholds {
  std::string path;
  std::vector<ThresholdRule> rules;
};

//! Reads and validates a thresholds file; throws UserError (`FILE:LINE: KEY: expected ...`) on a
//! bad one. Called before a suite runs, so that a typo costs nothing.
Thresholds loadThresholds(const std::string& path);

struct CheckOutcome {
  int checks = 0;                       //!< (rule, scenario, variant) triples evaluated
  std::vector<std::string> violations;  //!< one line each
  bool passed() const { return violations.empty(); }
  //! "all 12 checks passed" or "3 of 12 checks failed".
  std::string summaryLine() const;
};

//! Evaluates every rule on every (scenario, variant) it selects. A rule that selects nothing is a
//! violation (a typo in a glob must not pass silently), and so is a metric without a value (a
//! median over no reached goal, a rate over no goal).
CheckOutcome runChecks(const SuiteAnalysis& analysis, const Thresholds& thresholds);

//! loadResultSet + analyse (summaries only) + runChecks.
CheckOutcome checkResults(const std::string& results_dir, const Thresholds& thresholds);

}  // namespace ob::report
