#pragma once
/// Statistics of the report: location and spread, percentile bootstrap confidence intervals and
/// the Mann-Whitney U test with Cliff's delta. Every random draw is seeded by the caller, so a
/// report rebuilt from the same records prints the same intervals.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace planbench::results {

/// A closed interval [low, high]; NaN bounds when there was nothing to estimate from.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// How the intervals are computed.
struct StatsOptions {
  double confidence = 0.95;  ///< two-sided coverage of every interval
  int resamples = 2000;      ///< bootstrap resamples
  uint64_t seed = 20200063;  ///< seed of the bootstrap streams (the paper's DOI suffix)

  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// Wilson's score interval of a binomial proportion, `successes` of `trials` (Wilson 1927): it
/// stays inside [0, 1] and keeps its coverage at 0 or n of n, where the normal interval
/// collapses to a point. NaN bounds for no trials.
Interval WilsonInterval(int successes, int trials, double confidence = 0.95);

/// Arithmetic mean; NaN for no values.
double Mean(const std::vector<double>& values);
/// Sample standard deviation (n - 1 in the denominator); NaN for fewer than two values.
double SampleSd(const std::vector<double>& values);
/// Median (mean of the two middle values for an even count); NaN for no values.
double Median(std::vector<double> values);
/// Quantile q in [0, 1] of sorted values with linear interpolation (Hyndman-Fan type 7, the
/// default of R and NumPy); NaN for no values.
double QuantileSorted(const std::vector<double>& sorted, double q);

/// Percentile bootstrap interval of the mean (Efron 1979): resample with replacement, take the
/// (1-c)/2 and (1+c)/2 quantiles of the resampled means. A single value gives [v, v].
Interval BootstrapMeanCi(const std::vector<double>& values, const StatsOptions& options);

/// Percentile bootstrap interval of the median, as BootstrapMeanCi: for one sample of paired
/// values (a ratio per query), where the median's robustness matters more than the mean's.
Interval BootstrapMedianCi(const std::vector<double>& values, const StatsOptions& options);

/// Everything the report prints about one metric of one configuration on one scene.
struct Summary {
  int runs = 0;     ///< runs considered
  int values = 0;   ///< runs that had a value
  int missing = 0;  ///< runs without a value (not solved, not converged, ...): never averaged
  double mean = 0.0, sd = 0.0, median = 0.0;
  Interval ci;  ///< bootstrap interval of the mean
};

/// Summarises values of which some may be missing (std::nullopt or non-finite).
Summary Summarize(const std::vector<std::optional<double>>& values, const StatsOptions& options);

/// The Mann-Whitney U test of two independent samples (Mann & Whitney 1947).
struct MannWhitney {
  int n_a = 0, n_b = 0;
  double u_a = 0.0;    ///< pairs (a_i, b_j) with a_i > b_j, ties counted one half
  double u_b = 0.0;    ///< n_a * n_b - u_a
  double p = 1.0;      ///< two-sided p-value
  bool exact = false;  ///< p from the exact null distribution (no ties, small samples)
  /// Cliff's delta, P(a > b) - P(a < b) in [-1, 1] (equal to the rank-biserial correlation);
  /// negative when a tends to be smaller than b.
  double cliffs_delta = 0.0;
};

/// Two-sided test of a against b. Exact p-value without ties when both samples have at most
/// 50 values; otherwise the normal approximation with tie and continuity corrections.
/// Empty samples give p = 1 (nothing to test).
MannWhitney MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

/// Relative change of the mean of b against the mean of a, (mean_b - mean_a) / |mean_a|,
/// with a percentile bootstrap interval (a and b resampled independently).
struct RelativeChange {
  double estimate = 0.0;
  Interval ci;
};

/// The relative change of b against a; NaN when a sample is empty or mean_a is 0.
RelativeChange RelativeChangeOfMeans(const std::vector<double>& a, const std::vector<double>& b,
                                     const StatsOptions& options);

/// A robust effect of b against a with its percentile bootstrap interval (a and b resampled
/// independently). Robust because a few slow runs on a loaded machine move a mean of
/// millisecond timings by tens of percent but leave medians where they were.
struct Effect {
  double estimate = 0.0;
  Interval ci;
};

/// median(b) / median(a): 0.5 is "b takes half the time of a". NaN when a sample is empty or
/// median(a) is 0; resamples whose median(a) is 0 are left out of the interval.
Effect RatioOfMedians(const std::vector<double>& a, const std::vector<double>& b,
                      const StatsOptions& options);

/// The Hodges-Lehmann shift of b against a (Hodges & Lehmann 1963): the median of the n_a * n_b
/// pairwise differences b_j - a_i, the location shift that the Mann-Whitney test tests. NaN
/// when a sample is empty.
Effect HodgesLehmannShift(const std::vector<double>& a, const std::vector<double>& b,
                          const StatsOptions& options);

}  // namespace planbench::results
