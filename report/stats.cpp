#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace ob::report {
namespace {

double normalSf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

//! quantile(values, 0.5) without a full sort: the same type-7 formula on the same two order
//! statistics, so the result is bit-identical; reorders `values`.
double medianInPlace(std::vector<double>& values) {
  const double h = (static_cast<double>(values.size()) - 1.0) * 0.5;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(lo), values.end());
  const double v_lo = values[lo];
  const double v_hi = lo + 1 < values.size()
                          ? *std::min_element(values.begin() + static_cast<long>(lo) + 1, values.end())
                          : v_lo;
  return v_lo + (h - static_cast<double>(lo)) * (v_hi - v_lo);
}

}  // namespace

Interval wilsonInterval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  if (k < 0 || k > n) throw std::invalid_argument("wilsonInterval: k must be in [0, n]");
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemarExactP(int b, int c) {
  if (b < 0 || c < 0) throw std::invalid_argument("mcnemarExactP: counts must be >= 0");
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // P[X <= k] for X ~ Bin(n, 1/2), summed in log space so large n does not overflow.
  double cdf = 0.0;
  double log_choose = 0.0;  // log C(n, 0)
  const double log_half_n = n * std::log(0.5);
  for (int i = 0; i <= k; ++i) {
    if (i > 0) log_choose += std::log(static_cast<double>(n - i + 1)) - std::log(static_cast<double>(i));
    cdf += std::exp(log_choose + log_half_n);
  }
  return std::min(1.0, 2.0 * cdf);
}

std::optional<int> pairsNeededForExactTest(double major, double alpha, int max_n) {
  major = std::clamp(std::isfinite(major) ? major : 0.5, 0.5, 1.0);
  for (int n = 1; n <= max_n; ++n) {
    const int k = static_cast<int>(std::lround(major * n));
    if (mcnemarExactP(n - k, k) < alpha) return n;
  }
  return std::nullopt;
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("wilcoxonSignedRank: samples differ in length");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double di = x[i] - y[i];
    if (di != 0.0 && std::isfinite(di)) d.push_back(di);
  }
  WilcoxonResult r;
  r.n = static_cast<int>(d.size());
  if (r.n == 0) return r;

  // Average ranks of |d|.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  std::vector<double> rank(d.size());
  double tie_term = 0.0;  // sum of (t^3 - t) over tie groups
  bool ties = false;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
    const double avg = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = avg;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    i = j + 1;
  }
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r.w_plus : r.w_minus) += rank[i];
  r.statistic = std::min(r.w_plus, r.w_minus);

  const int n = r.n;
  if (!ties && n <= 50) {
    // Exact null distribution of W+ : counts of subsets of {1..n} with each rank sum.
    const int max_sum = n * (n + 1) / 2;
    std::vector<double> count(static_cast<std::size_t>(max_sum) + 1, 0.0);
    count[0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      for (int s = max_sum; s >= k; --s)
        count[static_cast<std::size_t>(s)] += count[static_cast<std::size_t>(s - k)];
    }
    const double total = std::ldexp(1.0, n);
    const int w = static_cast<int>(std::lround(r.statistic));
    double tail = 0.0;
    for (int s = 0; s <= w; ++s) tail += count[static_cast<std::size_t>(s)];
    r.p_value = std::min(1.0, 2.0 * tail / total);
    r.exact = true;
  } else {
    const double mu = n * (n + 1) / 4.0;
    const double var = n * (n + 1) * (2.0 * n + 1) / 24.0 - tie_term / 48.0;
    if (var <= 0.0) {
      r.p_value = 1.0;
    } else {
      const double z = std::max(0.0, std::fabs(r.w_plus - mu) - 0.5) / std::sqrt(var);
      r.p_value = std::min(1.0, 2.0 * normalSf(z));
    }
    r.exact = false;
  }
  return r;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double median(const std::vector<double>& values) { return quantile(values, 0.5); }

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

Interval bootstrapInterval(const std::vector<double>& values, Statistic statistic, std::uint64_t seed,
                           int resamples, double confidence) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty() || resamples <= 0) return {nan, nan};
  std::mt19937_64 rng(seed);
  // Index draws as rng() % n (bias ~ n / 2^64, negligible) rather than uniform_int_distribution,
  // whose algorithm differs between standard libraries: same seed, same interval everywhere.
  const std::uint64_t n = values.size();
  std::vector<double> stats;
  stats.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> sample(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (auto& s : sample) {
      const std::uint64_t idx = rng() % n;
      s = values[idx];
    }
    stats.push_back(statistic == Statistic::kMedian ? medianInPlace(sample) : mean(sample));
  }
  const double alpha = (1.0 - confidence) / 2.0;
  return {quantile(stats, alpha), quantile(stats, 1.0 - alpha)};
}

}  // namespace ob::report
