// Micro-benchmarks of results/: the statistics every report cell and claim costs.
#include <benchmark/benchmark.h>

#include <random>

#include "results/stats.h"

namespace {

std::vector<double> Sample(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> d(10.0, 2.0);
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

// One report cell: a 95% percentile-bootstrap interval of the mean of n runs.
void BM_BootstrapMeanCi(benchmark::State& state) {
  const auto v = Sample(static_cast<int>(state.range(0)), 1);
  const planbench::results::StatsOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(planbench::results::BootstrapMeanCi(v, options));
}
BENCHMARK(BM_BootstrapMeanCi)->Arg(3)->Arg(30)->Unit(benchmark::kMicrosecond);

// One claim test: Mann-Whitney U with the exact null distribution (n x n, no ties).
void BM_MannWhitneyExact(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto a = Sample(n, 1), b = Sample(n, 2);
  for (auto _ : state) benchmark::DoNotOptimize(planbench::results::MannWhitneyU(a, b));
}
BENCHMARK(BM_MannWhitneyExact)->Arg(3)->Arg(30)->Unit(benchmark::kMicrosecond);

}  // namespace
