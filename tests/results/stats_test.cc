#include "results/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace planbench::results {
namespace {

TEST(Stats, MeanSdAndMedianOfAHandComputedSample) {
  // Sum 40 over 8 values; squared deviations 9+1+1+1+0+0+4+16 = 32, sd = sqrt(32/7).
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(v), 5.0);
  EXPECT_DOUBLE_EQ(SampleSd(v), std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(Median(v), 4.5);
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(SampleSd({1.0})));
}

TEST(Stats, WilsonsIntervalMatchesTheTextbookValuesAndStaysInZeroOne) {
  // Newcombe (1998), Table I: 0/10, 5/10 and 10/10 at 95%.
  const Interval none = WilsonInterval(0, 10), half = WilsonInterval(5, 10),
                 all = WilsonInterval(10, 10);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.high, 0.7634, 1e-4);
  EXPECT_NEAR(all.low, 0.7225, 1e-4);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(WilsonInterval(0, 0).low));
  // A higher confidence widens it.
  EXPECT_LT(WilsonInterval(5, 10, 0.99).low, half.low);
}

TEST(Stats, QuantilesInterpolateLinearly) {
  const std::vector<double> sorted = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(QuantileSorted(sorted, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(QuantileSorted(sorted, 0.25), 1.75);  // h = 3 * 0.25 = 0.75
  EXPECT_DOUBLE_EQ(QuantileSorted(sorted, 1.0), 4.0);
}

TEST(Stats, SummaryCountsMissingValuesInsteadOfAveragingThem) {
  const Summary s = Summarize({1.0, std::nullopt, 3.0, std::nan("")}, StatsOptions{});
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.values, 2);
  EXPECT_EQ(s.missing, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  const Summary none = Summarize({std::nullopt, std::nullopt}, StatsOptions{});
  EXPECT_EQ(none.values, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(Stats, BootstrapIntervalIsReproducibleWithItsSeed) {
  const std::vector<double> v = {3.1, 2.7, 3.9, 4.4, 2.2, 3.3, 3.0, 5.1, 2.9, 3.6};
  StatsOptions a, b;
  b.seed = a.seed + 1;
  const Interval first = BootstrapMeanCi(v, a), again = BootstrapMeanCi(v, a),
                 other = BootstrapMeanCi(v, b);
  EXPECT_EQ(first.low, again.low);
  EXPECT_EQ(first.high, again.high);
  EXPECT_TRUE(first.low != other.low || first.high != other.high);
  EXPECT_LT(first.low, Mean(v));
  EXPECT_GT(first.high, Mean(v));
  EXPECT_GE(first.low, 2.2);
  EXPECT_LE(first.high, 5.1);
  const Interval constant = BootstrapMeanCi({7, 7, 7}, a);
  EXPECT_EQ(constant.low, 7.0);
  EXPECT_EQ(constant.high, 7.0);
}

TEST(Stats, BootstrapAgreesWithTheNormalIntervalOnALargeSample) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> d(10.0, 2.0);
  std::vector<double> v(400);
  for (auto& x : v) x = d(rng);
  const Interval ci = BootstrapMeanCi(v, StatsOptions{});
  const double half = 1.96 * SampleSd(v) / std::sqrt(400.0);  // about 0.196
  EXPECT_NEAR(ci.low, Mean(v) - half, 0.2 * half);
  EXPECT_NEAR(ci.high, Mean(v) + half, 0.2 * half);
}

TEST(Stats, TheMedianIntervalIgnoresAnOutlierThatMovesTheMeanInterval) {
  // Nine ratios near 0.1 and one query where the loaded policy was 50 times slower.
  const std::vector<double> v = {0.08, 0.09, 0.1, 0.1, 0.11, 0.12, 0.09, 0.1, 0.11, 5.0};
  const StatsOptions o;
  const Interval median = BootstrapMedianCi(v, o), again = BootstrapMedianCi(v, o);
  EXPECT_EQ(median.low, again.low);
  EXPECT_EQ(median.high, again.high);
  EXPECT_LE(median.low, Median(v));
  EXPECT_GE(median.high, Median(v));
  EXPECT_LT(median.high, 0.2);
  EXPECT_GT(BootstrapMeanCi(v, o).high, 0.5);
  EXPECT_TRUE(std::isnan(BootstrapMedianCi({}, o).low));
}

TEST(Stats, MannWhitneyOnTheTextbookExample) {
  // Mann & Whitney's setting as in SciPy's documentation: U counts the pairs where a male
  // exceeds a female: 19 > 3, 22 > 4, 16 > 2, 29 > 4, 24 > 4 females, U = 17 of 20 pairs.
  // Exact two-sided p: 2 P(U <= 3) = 2 * 7 / 126 (7 of the C(9, 4) = 126 orderings).
  const MannWhitney r = MannWhitneyU({19, 22, 16, 29, 24}, {20, 11, 17, 12});
  EXPECT_DOUBLE_EQ(r.u_a, 17.0);
  EXPECT_DOUBLE_EQ(r.u_b, 3.0);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p, 14.0 / 126.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.cliffs_delta, 2.0 * 17.0 / 20.0 - 1.0);
}

TEST(Stats, MannWhitneyWithTiesUsesTheCorrectedNormalApproximation) {
  // U_a = 0 + 0.5 + 0.5 + 2 + 3 = 6 (ties count one half); ties 2 (x3) and 3 (x3) enter the
  // variance; SciPy's asymptotic p with continuity correction is 0.1130499788563229.
  const MannWhitney r = MannWhitneyU({1, 2, 2, 3, 4}, {2, 3, 3, 5, 6, 6});
  EXPECT_DOUBLE_EQ(r.u_a, 6.0);
  EXPECT_FALSE(r.exact);
  EXPECT_NEAR(r.p, 0.1130499788563229, 1e-12);
}

TEST(Stats, ExactMannWhitneyMatchesBruteForceEnumeration) {
  const std::vector<double> a = {1, 3, 5, 7}, b = {2, 4, 6, 8, 9};
  const MannWhitney r = MannWhitneyU(a, b);
  EXPECT_DOUBLE_EQ(r.u_a, 6.0);
  // Every choice of 4 of the 9 ranks for a: count the U_a values at most min(U_a, U_b) = 6.
  int tail = 0, total = 0;
  for (int mask = 0; mask < (1 << 9); ++mask) {
    if (__builtin_popcount(mask) != 4) continue;
    ++total;
    int u = 0;
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < 9; ++j) {
        if ((mask >> i & 1) && !(mask >> j & 1) && i > j) ++u;
      }
    }
    if (u <= 6) ++tail;
  }
  EXPECT_EQ(total, 126);
  EXPECT_NEAR(r.p, 2.0 * tail / total, 1e-12);
  EXPECT_NEAR(r.p, 0.4126984126984127, 1e-12);  // SciPy, method="exact"
}

TEST(Stats, SeparatedSamplesGiveTheSmallestExactPAndFullEffect) {
  const MannWhitney r = MannWhitneyU({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u_a, 0.0);
  EXPECT_NEAR(r.p, 2.0 / 20.0, 1e-12);  // 2 of the C(6, 3) = 20 orderings are as extreme
  EXPECT_DOUBLE_EQ(r.cliffs_delta, -1.0);
  EXPECT_DOUBLE_EQ(MannWhitneyU({}, {1.0}).p, 1.0);
  EXPECT_DOUBLE_EQ(MannWhitneyU({2, 2}, {2, 2}).p, 1.0);  // all tied: no evidence
}

TEST(Stats, RelativeChangeOfMeansWithItsInterval) {
  const RelativeChange half = RelativeChangeOfMeans({10, 10, 10}, {5, 5, 5}, StatsOptions{});
  EXPECT_DOUBLE_EQ(half.estimate, -0.5);
  EXPECT_DOUBLE_EQ(half.ci.low, -0.5);
  EXPECT_DOUBLE_EQ(half.ci.high, -0.5);
  // Negative means (rewards): less negative is a positive change against |base|.
  EXPECT_DOUBLE_EQ(RelativeChangeOfMeans({-10}, {-6}, StatsOptions{}).estimate, 0.4);
  const RelativeChange spread =
      RelativeChangeOfMeans({9, 10, 11, 10}, {4, 5, 6, 5}, StatsOptions{});
  EXPECT_LT(spread.ci.low, -0.5);
  EXPECT_GT(spread.ci.high, -0.5);
  EXPECT_TRUE(std::isnan(RelativeChangeOfMeans({}, {1}, StatsOptions{}).estimate));
}

TEST(Stats, RatioOfMediansOfAHandComputedPair) {
  // Medians 3 and 1.5; the outlier 100 moves the mean of a, not its median.
  const Effect r = RatioOfMedians({1, 2, 3, 4, 100}, {0.5, 1, 1.5, 2, 3}, StatsOptions{});
  EXPECT_DOUBLE_EQ(r.estimate, 0.5);
  const Effect constant = RatioOfMedians({4, 4, 4}, {1, 1, 1}, StatsOptions{});
  EXPECT_DOUBLE_EQ(constant.estimate, 0.25);
  EXPECT_DOUBLE_EQ(constant.ci.low, 0.25);
  EXPECT_DOUBLE_EQ(constant.ci.high, 0.25);
  EXPECT_TRUE(std::isnan(RatioOfMedians({0, 0}, {1}, StatsOptions{}).estimate));
  EXPECT_TRUE(std::isnan(RatioOfMedians({}, {1}, StatsOptions{}).estimate));
}

TEST(Stats, HodgesLehmannShiftIsTheMedianOfThePairwiseDifferences) {
  // b - a over all pairs: 3 5 7 / 2 4 6 / 1 3 5, sorted 1 2 3 3 4 5 5 6 7: median 4.
  const Effect s = HodgesLehmannShift({1, 2, 3}, {4, 6, 8}, StatsOptions{});
  EXPECT_DOUBLE_EQ(s.estimate, 4.0);
  EXPECT_GE(s.ci.low, 1.0);
  EXPECT_LE(s.ci.high, 7.0);
  const Effect constant = HodgesLehmannShift({2, 2}, {3, 3, 3}, StatsOptions{});
  EXPECT_DOUBLE_EQ(constant.estimate, 1.0);
  EXPECT_DOUBLE_EQ(constant.ci.low, 1.0);
  EXPECT_DOUBLE_EQ(constant.ci.high, 1.0);
  EXPECT_TRUE(std::isnan(HodgesLehmannShift({1}, {}, StatsOptions{}).estimate));
}

TEST(Stats, ARobustEffectSeesWhatOneSlowRunHidesInTheMeans) {
  // Nine of ten runs take half the time; one slow run brings the mean back to the base's.
  const std::vector<double> base(10, 1.0);
  const std::vector<double> other = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 5.5};
  EXPECT_NEAR(RelativeChangeOfMeans(base, other, StatsOptions{}).estimate, 0.0, 1e-12);
  const Effect ratio = RatioOfMedians(base, other, StatsOptions{});
  EXPECT_DOUBLE_EQ(ratio.estimate, 0.5);
  EXPECT_LT(ratio.ci.high, 1.0);
  const Effect shift = HodgesLehmannShift(base, other, StatsOptions{});
  EXPECT_DOUBLE_EQ(shift.estimate, -0.5);
  EXPECT_LT(shift.ci.high, 0.0);
}

}  // namespace
}  // namespace planbench::results
