#include "results/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

namespace planbench::results {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Number of orderings of m a's and n b's (no ties) for every value of U_a, by the recursion on
// the largest element: an a there beats all n b's, a b there adds nothing.
std::vector<double> ExactUCounts(int m, int n) {
  // table[i][j] = counts for (i a's, j b's); built row by row, keeping rows i-1 and i.
  std::vector<std::vector<double>> prev(n + 1), cur(n + 1);
  for (int j = 0; j <= n; ++j) prev[j] = {1.0};  // no a's: U = 0 in one way
  for (int i = 1; i <= m; ++i) {
    cur[0] = {1.0};  // no b's: U = 0 in one way
    for (int j = 1; j <= n; ++j) {
      std::vector<double> counts(i * j + 1, 0.0);
      const auto& with_a_last = prev[j];     // (i-1, j), shifted by j
      const auto& with_b_last = cur[j - 1];  // (i, j-1)
      for (size_t u = 0; u < with_a_last.size(); ++u) counts[u + j] += with_a_last[u];
      for (size_t u = 0; u < with_b_last.size(); ++u) counts[u] += with_b_last[u];
      cur[j] = std::move(counts);
    }
    std::swap(prev, cur);
  }
  return prev[n];
}

std::vector<double> Resample(const std::vector<double>& values, std::mt19937_64& rng) {
  std::uniform_int_distribution<size_t> pick(0, values.size() - 1);
  std::vector<double> out(values.size());
  for (auto& v : out) v = values[pick(rng)];
  return out;
}

Interval PercentileInterval(std::vector<double> estimates, double confidence) {
  if (estimates.empty()) return {kNaN, kNaN};
  std::sort(estimates.begin(), estimates.end());
  const double alpha = 1.0 - confidence;
  return {QuantileSorted(estimates, 0.5 * alpha), QuantileSorted(estimates, 1.0 - 0.5 * alpha)};
}

}  // namespace

std::string StatsOptions::Validate() const {
  if (!(confidence > 0.0 && confidence < 1.0)) return "confidence must be in (0, 1)";
  if (resamples < 100) return "resamples must be >= 100";
  return "";
}

namespace {
// The standard normal quantile of p in (0, 1): the x with Phi(x) = p, by bisection on
// Phi(x) = erfc(-x / sqrt(2)) / 2 (monotone; 100 halvings of [-40, 40] reach double precision).
double NormalQuantile(double p) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

Interval WilsonInterval(int successes, int trials, double confidence) {
  if (trials <= 0) return {std::nan(""), std::nan("")};
  const double z = NormalQuantile(0.5 + 0.5 * confidence);
  const double n = trials, p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double SampleSd(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  const double mean = Mean(values);
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

double QuantileSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return QuantileSorted(values, 0.5);
}

Interval BootstrapMeanCi(const std::vector<double>& values, const StatsOptions& options) {
  if (values.empty()) return {kNaN, kNaN};
  std::mt19937_64 rng(options.seed);
  std::vector<double> means(options.resamples);
  for (auto& m : means) m = Mean(Resample(values, rng));
  return PercentileInterval(std::move(means), options.confidence);
}

Interval BootstrapMedianCi(const std::vector<double>& values, const StatsOptions& options) {
  if (values.empty()) return {kNaN, kNaN};
  std::mt19937_64 rng(options.seed);
  std::vector<double> medians(options.resamples);
  for (auto& m : medians) m = Median(Resample(values, rng));
  return PercentileInterval(std::move(medians), options.confidence);
}

Summary Summarize(const std::vector<std::optional<double>>& values, const StatsOptions& options) {
  Summary s;
  s.runs = static_cast<int>(values.size());
  std::vector<double> present;
  for (const auto& v : values) {
    if (v && std::isfinite(*v)) present.push_back(*v);
  }
  s.values = static_cast<int>(present.size());
  s.missing = s.runs - s.values;
  s.mean = Mean(present);
  s.sd = SampleSd(present);
  s.median = Median(present);
  s.ci = BootstrapMeanCi(present, options);
  return s;
}

MannWhitney MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitney r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  if (a.empty() || b.empty()) return r;
  const double pairs = static_cast<double>(r.n_a) * r.n_b;
  for (double x : a) {
    for (double y : b) r.u_a += x > y ? 1.0 : (x == y ? 0.5 : 0.0);
  }
  r.u_b = pairs - r.u_a;
  r.cliffs_delta = 2.0 * r.u_a / pairs - 1.0;

  // Tie groups of the pooled sample, for the exactness test and the variance correction.
  std::map<double, int> counts;
  for (double x : a) ++counts[x];
  for (double y : b) ++counts[y];
  const bool ties = counts.size() < a.size() + b.size();
  if (!ties && r.n_a <= 50 && r.n_b <= 50) {
    const auto ways = ExactUCounts(r.n_a, r.n_b);
    double total = 0.0, tail = 0.0;
    const double u_min = std::min(r.u_a, r.u_b);
    for (size_t u = 0; u < ways.size(); ++u) {
      total += ways[u];
      if (static_cast<double>(u) <= u_min) tail += ways[u];
    }
    r.p = std::min(1.0, 2.0 * tail / total);
    r.exact = true;
    return r;
  }
  const double n = r.n_a + r.n_b;
  double tie_term = 0.0;
  for (const auto& [value, t] : counts) tie_term += static_cast<double>(t) * t * t - t;
  const double var = pairs / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (!(var > 0.0)) return r;  // every value tied: no evidence either way
  const double z = (std::max(r.u_a, r.u_b) - 0.5 * pairs - 0.5) / std::sqrt(var);
  r.p = std::min(1.0, std::erfc(std::max(z, 0.0) / std::sqrt(2.0)));
  return r;
}

RelativeChange RelativeChangeOfMeans(const std::vector<double>& a, const std::vector<double>& b,
                                     const StatsOptions& options) {
  RelativeChange r{kNaN, {kNaN, kNaN}};
  if (a.empty() || b.empty()) return r;
  const double ma = Mean(a);
  if (ma == 0.0) return r;
  r.estimate = (Mean(b) - ma) / std::abs(ma);
  std::mt19937_64 rng(options.seed);
  std::vector<double> changes;
  changes.reserve(options.resamples);
  for (int i = 0; i < options.resamples; ++i) {
    const double ra = Mean(Resample(a, rng));
    const double rb = Mean(Resample(b, rng));
    if (ra != 0.0) changes.push_back((rb - ra) / std::abs(ra));
  }
  r.ci = PercentileInterval(std::move(changes), options.confidence);
  return r;
}

Effect RatioOfMedians(const std::vector<double>& a, const std::vector<double>& b,
                      const StatsOptions& options) {
  Effect r{kNaN, {kNaN, kNaN}};
  if (a.empty() || b.empty()) return r;
  const double ma = Median(a);
  if (ma == 0.0) return r;
  r.estimate = Median(b) / ma;
  std::mt19937_64 rng(options.seed);
  std::vector<double> ratios;
  ratios.reserve(options.resamples);
  for (int i = 0; i < options.resamples; ++i) {
    const double ra = Median(Resample(a, rng));
    const double rb = Median(Resample(b, rng));
    if (ra != 0.0) ratios.push_back(rb / ra);
  }
  r.ci = PercentileInterval(std::move(ratios), options.confidence);
  return r;
}

namespace {
double PairwiseShift(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d;
  d.reserve(a.size() * b.size());
  for (double x : a) {
    for (double y : b) d.push_back(y - x);
  }
  return Median(std::move(d));
}
}  // namespace

Effect HodgesLehmannShift(const std::vector<double>& a, const std::vector<double>& b,
                          const StatsOptions& options) {
  Effect r{kNaN, {kNaN, kNaN}};
  if (a.empty() || b.empty()) return r;
  r.estimate = PairwiseShift(a, b);
  std::mt19937_64 rng(options.seed);
  std::vector<double> shifts(options.resamples);
  for (auto& s : shifts) {
    const auto ra = Resample(a, rng);
    s = PairwiseShift(ra, Resample(b, rng));
  }
  r.ci = PercentileInterval(std::move(shifts), options.confidence);
  return r;
}

}  // namespace planbench::results
