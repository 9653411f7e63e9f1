#pragma once

#include <optional>
#include <string>

#include "report/stats.hpp"

// Number formatting shared by report, compare and check: every missing or non-finite value is
// printed as "—", so no table ever shows "nan" or "inf".
namespace ob::report {

inline constexpr const char* kMissing = "—";

//! `v` with `decimals` digits; "—" when absent or not finite.
std::string fmt(std::optional<double> v, int decimals = 2);
//! A signed value ("+0.12", "-0.30"); "—" when absent.
std::string fmtSigned(std::optional<double> v, int decimals = 2);
//! A fraction as a percentage: 0.333 -> "33.3%".
std::string fmtPct(std::optional<double> fraction, int decimals = 1);
//! "k/n (33.3%)"; "0/0" reads "no goals".
std::string fmtRate(int k, int n);
//! "[lo, hi]" with `decimals`; as percentages when `percent`.
std::string fmtInterval(const Interval& ci, int decimals = 2, bool percent = false);
//! A p-value: "0.031", "< 0.001"; bold (**...**) when below `alpha`.
std::string fmtP(double p, double alpha);
//! "p = 0.031" or "p < 0.001", for sentences.
std::string pClause(double p);
//! median [q1, q3] of a non-empty sample, or "—".
std::string fmtMedianIqr(int n, double median, double q1, double q3, int decimals = 2);

//! A name made safe for a file name: [A-Za-z0-9_.-] kept, anything else '_'.
std::string fileSafe(const std::string& name);

}  // namespace ob::report
