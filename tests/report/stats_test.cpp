#include "report/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob::report {
namespace {

TEST(Wilson, MatchesNewcombe1998Table) {
  // Newcombe, "Two-sided confidence intervals for the single proportion", Stat Med 1998,
  // Table II, method 3 (Wilson score without continuity correction).
  struct Case {
    int k, n;
    double lo, hi;
  } cases[] = {
      {81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0, 0.1611}, {1, 29, 0.0061, 0.1718}};
  for (const auto& c : cases) {
    const auto ci = wilsonInterval(c.k, c.n);
    EXPECT_NEAR(ci.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
  const auto none = wilsonInterval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(McNemar, ExactBinomialTwoSided) {
  EXPECT_DOUBLE_EQ(mcnemarExactP(2, 8), 112.0 / 1024.0);  // 2 * (C(10,0)+C(10,1)+C(10,2)) / 2^10
  EXPECT_DOUBLE_EQ(mcnemarExactP(9, 1), 22.0 / 1024.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(5, 5), 1.0);
  EXPECT_NEAR(mcnemarExactP(0, 6), 2.0 / 64.0, 1e-15);
  // Large counts stay finite and symmetric.
  EXPECT_NEAR(mcnemarExactP(400, 600), mcnemarExactP(600, 400), 1e-15);
  EXPECT_LT(mcnemarExactP(400, 600), 1e-9);
}

TEST(Wilcoxon, ScipyDocumentationExample) {
  // scipy.stats.wilcoxon docs (Darwin's Zea mays differences): statistic 24, exact p 0.041259765625.
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const std::vector<double> zero(d.size(), 0.0);
  const auto r = wilcoxonSignedRank(d, zero);
  EXPECT_EQ(r.n, 15);
  EXPECT_DOUBLE_EQ(r.statistic, 24.0);
  EXPECT_DOUBLE_EQ(r.w_minus, 24.0);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_value, 0.041259765625);
}

TEST(Wilcoxon, HollanderWolfeDepressionData) {
  // R's ?wilcox.test example (Hollander & Wolfe 1973, p. 29): V = 40; one-sided p 0.01953,
  // so the two-sided p is 2 * 10 / 512.
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const auto r = wilcoxonSignedRank(x, y);
  EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
  EXPECT_DOUBLE_EQ(r.w_minus, 5.0);
  EXPECT_DOUBLE_EQ(r.p_value, 20.0 / 512.0);
}

TEST(Wilcoxon, TiesUseNormalApproximationWithTieCorrection) {
  // d = 1, 1, 2, 2, 2, -3: ranks 1.5 1.5 4 4 4 6 -> W+ = 15, W- = 6, n = 6.
  // var = 6*7*13/24 - ((2^3-2) + (3^3-3))/48 = 22.75 - 0.625; z = (|15 - 10.5| - 0.5)/sqrt(var).
  const std::vector<double> x = {1, 1, 2, 2, 2, -3, 0};
  const std::vector<double> y(x.size(), 0.0);
  const auto r = wilcoxonSignedRank(x, y);
  EXPECT_EQ(r.n, 6);  // the zero difference is dropped
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 15.0);
  const double z = 4.0 / std::sqrt(22.75 - 0.625);
  EXPECT_NEAR(r.p_value, std::erfc(z / std::sqrt(2.0)), 1e-12);
}

TEST(Wilcoxon, NoDifferencesGivesPOne) {
  const auto r = wilcoxonSignedRank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(r.n, 0);
  EXPECT_EQ(r.p_value, 1.0);
}

TEST(Quantile, Type7LikeNumpy) {
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.25), 1.75);  // numpy.quantile([1,2,3,4], .25)
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(Bootstrap, FixedSeedIsReproducibleAndCoversTheMedian) {
  std::vector<double> v;
  for (int i = 1; i <= 101; ++i) v.push_back(i);
  const auto a = bootstrapInterval(v, Statistic::kMedian, 42, 2000);
  const auto b = bootstrapInterval(v, Statistic::kMedian, 42, 2000);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 51.0);
  EXPECT_GT(a.hi, 51.0);
  // The median of 1..101 has standard error ~ 1.2533 * sd / sqrt(n) ~ 3.7; a 95% interval is
  // roughly +-7 wide on each side, not +-1 and not +-30.
  EXPECT_GT(a.hi - a.lo, 6.0);
  EXPECT_LT(a.hi - a.lo, 30.0);
  const auto m42 = bootstrapInterval(v, Statistic::kMean, 42, 2000);
  const auto m43 = bootstrapInterval(v, Statistic::kMean, 43, 2000);
  EXPECT_TRUE(m42.lo != m43.lo || m42.hi != m43.hi) << "a different seed should give a different interval";
}

TEST(Bootstrap, MedianMatchesTheDocumentedResamplingBitForBit) {
  // The documented procedure, written out: indices rng() % n from mt19937_64(seed), the type-7
  // median of each resample, type-7 percentiles of those. The fast path (nth_element) must give
  // the same doubles, for odd and even n.
  for (const std::size_t n : {7u, 8u}) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(std::sin(static_cast<double>(i) * 1.7) * 3.0);
    std::mt19937_64 rng(99);
    std::vector<double> medians;
    std::vector<double> sample(n);
    for (int b = 0; b < 500; ++b) {
      for (auto& x : sample) x = v[rng() % n];
      medians.push_back(median(sample));
    }
    const auto ci = bootstrapInterval(v, Statistic::kMedian, 99, 500);
    EXPECT_EQ(ci.lo, quantile(medians, 0.025)) << "n = " << n;
    EXPECT_EQ(ci.hi, quantile(medians, 0.975)) << "n = " << n;
  }
}

TEST(Bootstrap, ConstantSampleAndEmpty) {
  const auto ci = bootstrapInterval({2.5, 2.5, 2.5}, Statistic::kMean, 1, 500);
  EXPECT_DOUBLE_EQ(ci.lo, 2.5);
  EXPECT_DOUBLE_EQ(ci.hi, 2.5);
  EXPECT_TRUE(std::isnan(bootstrapInterval({}, Statistic::kMean, 1).lo));
}

}  // namespace
}  // namespace ob::report

namespace ob::report {
namespace {

// The fewest informative pairs with which McNemar's exact test reaches p < 0.05 at a given split.
TEST(PairsNeeded, SmallestNAtTheSplit) {
  EXPECT_EQ(pairsNeededForExactTest(1.0), 6);  // 2 / 2^6 = 0.031; 2 / 2^5 = 0.0625
  // 4 : 1 -> k = round(0.8 n): n = 12, k = 10: 2 (1 + 12 + 66) / 4096 = 0.0386; n = 11: 0.065.
  EXPECT_EQ(pairsNeededForExactTest(0.8), 12);
  EXPECT_LT(mcnemarExactP(2, 10), 0.05);
  EXPECT_GE(mcnemarExactP(2, 9), 0.05);
  EXPECT_EQ(pairsNeededForExactTest(0.5), std::nullopt);  // an even split never gets there
  EXPECT_EQ(pairsNeededForExactTest(1.0, 0.01), 8);       // 2 / 2^8 = 0.0078; 2 / 2^7 = 0.0156
}

}  // namespace
}  // namespace ob::report
