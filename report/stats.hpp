#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace ob::report {

//! A two-sided confidence interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

//! z of a two-sided 95% normal interval.
inline constexpr double kZ95 = 1.959963984540054;

//! Wilson score interval for a binomial proportion: `k` successes in `n` trials (Wilson 1927; no
//! continuity correction, Newcombe 1998 method 3). n == 0 gives [0, 1].
Interval wilsonInterval(int k, int n, double z = kZ95);

//! McNemar's exact test on paired binary outcomes: `b` pairs where only the first condition
//! succeeded, `c` where only the second did. Two-sided p = min(1, 2·P[X ≤ min(b,c)]),
//! X ~ Binomial(b + c, 1/2). No discordant pairs gives p = 1.
double mcnemarExactP(int b, int c);

//! Fewest informative pairs n (at most `max_n`) with which McNemar's exact test (a two-sided
//! binomial test at 1/2) reaches p < `alpha` when a fraction `major` of them (in [0.5, 1]) goes the
//! more frequent way: the smallest n with mcnemarExactP(n - k, k) < alpha, k = round(major · n).
//! 6 for major = 1 and alpha = 0.05; nullopt when no n ≤ max_n does (major near 0.5).
std::optional<int> pairsNeededForExactTest(double major, double alpha = 0.05, int max_n = 2000);

//! Result of Wilcoxon's signed-rank test on paired samples.
struct WilcoxonResult {
  int n = 0;               //!< pairs with a non-zero difference (zeros are dropped, Wilcoxon's method)
  double w_plus = 0.0;     //!< sum of ranks of positive differences x - y
  double w_minus = 0.0;    //!< sum of ranks of negative differences
  double statistic = 0.0;  //!< min(w_plus, w_minus), as scipy.stats.wilcoxon reports
  double p_value = 1.0;    //!< two-sided
  bool exact = false;      //!< exact null distribution (n ≤ 50, no ties) vs normal approximation
};

//! Wilcoxon signed-rank test of x - y (paired, same length). Ties get average ranks; the exact null
//! distribution is used when n ≤ 50 and there are no ties among |d|, otherwise the normal
//! approximation with the tie-corrected variance and a continuity correction of 0.5.
//! Fewer than one non-zero difference gives p = 1.
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y);

//! Statistic of a sample for the bootstrap.
enum class Statistic { kMedian, kMean };

//! Percentile bootstrap confidence interval of a statistic of `values` (e.g. the paired
//! differences), `resamples` resamples drawn with std::mt19937_64 seeded with `seed`, so the same
//! inputs and seed give the same interval. Empty input gives [NaN, NaN].
Interval bootstrapInterval(const std::vector<double>& values, Statistic statistic, std::uint64_t seed,
                           int resamples = 10000, double confidence = 0.95);

//! Sample quantile, linear interpolation between order statistics (Hyndman & Fan type 7, the
//! default of R and numpy). q in [0, 1]; empty input gives NaN.
double quantile(std::vector<double> values, double q);
double median(const std::vector<double>& values);
double mean(const std::vector<double>& values);

}  // namespace ob::report
