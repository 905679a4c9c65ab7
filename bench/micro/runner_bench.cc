// Micro-benchmark of bench/runner: what isolating one run in a child process costs (fork, pipes,
// the record sent back, appended and flushed), measured on a method that does almost nothing.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "bench/experiment.h"
#include "bench/runner.h"

namespace {

void BM_IsolatedRun(benchmark::State& state) {
  ::setenv("PLANBENCH_TEST_METHODS", "1", 1);
  char tmpl[] = "/tmp/planbench-micro-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  const std::string file = dir + "/one.yaml";
  std::ofstream(file) << "format: planbench-experiment/1\nname: one\nseeds: 1\nscenes: [P1]\n"
                         "methods: [{method: test-straight}]\n";
  const auto experiment = planbench::bench::LoadExperiment(file);
  planbench::bench::RunnerOptions options;
  options.progress = planbench::bench::ProgressStyle::kQuiet;
  int i = 0;
  for (auto _ : state) {
    options.out_dir = dir + "/out" + std::to_string(i++);
    benchmark::DoNotOptimize(planbench::bench::RunExperiment(experiment, options));
  }
  state.SetLabel("a one-run experiment: directory, fork, record, fdatasync");
  const std::string cleanup = "rm -rf '" + dir + "'";
  if (std::system(cleanup.c_str()) != 0)
    state.SkipWithError("cannot remove the temporary directory");
}
BENCHMARK(BM_IsolatedRun)->Unit(benchmark::kMillisecond)->Iterations(50);

}  // namespace
