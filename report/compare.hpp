#pragma once

#include <string>
#include <vector>

#include "report/document.hpp"
#include "report/result_set.hpp"

namespace ob::report {

struct CompareOptions {
  double alpha = 0.05;       //!< a paired test below it flags the change
  int resamples = 10000;     //!< bootstrap resamples
  std::string command_line;  //!< recorded in the header
};

//! One flagged change: which scenario, variant and metric, and what changed.
struct Change {
  std::string scenario, variant, metric;
  std::string text;  //!< one line: "crossing / layer_on: goals reached 6/9 -> 9/9, McNemar exact p = 0.031"
};

struct CompareResult {
  Document doc;
  int tests = 0;                   //!< paired tests that produced a p-value
  std::vector<Change> changes;     //!< tests with p < alpha
  std::vector<std::string> notes;  //!< scenarios or variants only in one folder, changed scenario files
};

//! Result folder B against A ("before" and "after" a change): each (scenario, variant) present in
//! both is paired on (seed, goal) between the folders, so every difference is B − A on the same
//! world and noise. The same tables as the report, as deltas, with the significant ones flagged.
CompareResult compareResults(const ResultSet& a, const ResultSet& b, const CompareOptions& options);

}  // namespace ob::report
