// Micro-benchmarks of maps/: building the lattice tables the grid learners step on.
#include <benchmark/benchmark.h>

#include "geometry/world.h"
#include "maps/lattice.h"
#include "maps/scene.h"

namespace {

void BM_LatticeBuildP1(benchmark::State& state) {
  const auto scene =
      planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  for (auto _ : state) {
    planbench::maps::Lattice lattice(problem, {static_cast<int>(state.range(0))});
    benchmark::DoNotOptimize(lattice.num_states());
  }
}
BENCHMARK(BM_LatticeBuildP1)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
