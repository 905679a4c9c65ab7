// Micro-benchmarks of planners/: the grid searches, RRT* to its first solution, the smoother.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "geometry/metrics.h"
#include "geometry/world.h"
#include "maps/lattice.h"
#include "maps/movingai.h"
#include "maps/scene.h"
#include "planners/grid/astar.h"
#include "planners/grid/grid_astar.h"
#include "planners/grid/theta_star.h"
#include "planners/sampling/geometric_planner.h"
#include "planners/sampling/plain_ompl.h"
#include "planners/smoothing/smoother.h"

namespace {

using namespace planbench;

struct SceneFixture {
  maps::Scene scene;
  std::shared_ptr<const geometry::World> world;
  geometry::Problem problem;
  explicit SceneFixture(const std::string& name)
      : scene(maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + name + ".yaml")),
        world(scene.BuildWorld()),
        problem(scene.MakeProblem(world)) {}
};

// The search alone, on P1's prebuilt 40 x 40 lattice.
void BM_AStarSearchP1Lattice(benchmark::State& state) {
  const SceneFixture f("P1");
  const maps::Lattice lattice(f.problem, {1});
  const planners::AStarOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    auto r = planners::LatticeAStarSearch(lattice, lattice.start_cell(), options);
    benchmark::DoNotOptimize(r.cost);
  }
}
BENCHMARK(BM_AStarSearchP1Lattice)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// The `astar` Method's whole query on P1: building the lattice's swept move tables, then search.
void BM_AStarSolveP1(benchmark::State& state) {
  const SceneFixture f("P1");
  planners::AStarMethod astar;
  for (auto _ : state) {
    auto r = astar.Solve(f.problem, {}, 1);
    benchmark::DoNotOptimize(r.path.size());
  }
}
BENCHMARK(BM_AStarSolveP1)->Unit(benchmark::kMillisecond);

// Every problem of Berlin_0_256's scenario file per iteration; `per_problem` is the mean.
void BM_GridAStarBerlinAllProblems(benchmark::State& state) {
  const std::string dir = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/";
  const auto grid = maps::LoadMovingAiMap(dir + "Berlin_0_256.map");
  const auto problems = maps::LoadMovingAiScenarios(dir + "Berlin_0_256.map.scen");
  planners::GridAStar search(grid);
  for (auto _ : state) {
    double total = 0.0;
    for (const auto& p : problems)
      total += search.Search(p.start_x, p.start_y, p.goal_x, p.goal_y).length;
    benchmark::DoNotOptimize(total);
  }
  state.counters["per_problem"] = benchmark::Counter(
      static_cast<double>(problems.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GridAStarBerlinAllProblems)->Unit(benchmark::kMillisecond);

void BM_ThetaStarP1(benchmark::State& state) {
  const SceneFixture f("P1");
  planners::ThetaStarMethod theta;
  for (auto _ : state) {
    auto r = theta.Solve(f.problem, {}, 1);
    benchmark::DoNotOptimize(r.path.size());
  }
}
BENCHMARK(BM_ThetaStarP1)->Unit(benchmark::kMillisecond);

// RRT* stopped at its first solution, over a cycle of seeds (the time depends on the seed).
void BM_RrtStarFirstSolutionP1(benchmark::State& state) {
  const SceneFixture f("P1");
  planners::OmplGeometricMethod rrt_star(planners::GeometricPlanner::kRrtStar);
  rrt_star.params().Set("stop_on_first_solution", "true");
  uint64_t seed = 0;
  for (auto _ : state) {
    auto r = rrt_star.Solve(f.problem, {}, ++seed % 32);
    benchmark::DoNotOptimize(r.path.size());
  }
}
BENCHMARK(BM_RrtStarFirstSolutionP1)->Unit(benchmark::kMillisecond);

// planbench's first-solution query (rrt-star, stop_on_first_solution) beside the plain OMPL
// program with the same settings (PlainOmplFirstSolution), on the same 32 seeds, which give
// both the same paths (tests/planners/plain_ompl_test.cc): the difference is planbench's
// overhead per query. Arg: the scene (1-3).
const char* SceneName(int64_t k) { return k == 1 ? "P1" : k == 2 ? "P2" : "P3"; }

void BM_FirstSolutionPlanbench(benchmark::State& state) {
  const SceneFixture f(SceneName(state.range(0)));
  planners::OmplGeometricMethod rrt_star(planners::GeometricPlanner::kRrtStar);
  rrt_star.params().Set("stop_on_first_solution", "true");
  uint64_t seed = 0;
  for (auto _ : state) {
    auto r = rrt_star.Solve(f.problem, {}, ++seed % 32);
    benchmark::DoNotOptimize(r.path.size());
  }
}
BENCHMARK(BM_FirstSolutionPlanbench)->DenseRange(1, 3)->Unit(benchmark::kMicrosecond);

void BM_FirstSolutionPlainOmpl(benchmark::State& state) {
  const SceneFixture f(SceneName(state.range(0)));
  const planners::GeometricPlannerOptions options;
  uint64_t seed = 0;
  for (auto _ : state) {
    auto path = planners::PlainOmplFirstSolution(f.problem, planners::GeometricPlanner::kRrtStar,
                                                 options, ++seed % 32, 1.0);
    benchmark::DoNotOptimize(path.size());
  }
}
BENCHMARK(BM_FirstSolutionPlainOmpl)->DenseRange(1, 3)->Unit(benchmark::kMicrosecond);

// The smoother on P1's 8-neighbour lattice A* path (74 poses, every 45-degree corner) resampled
// to 100 waypoints or more (every vertex is kept), and on the Theta* path resampled to about 100.
void BM_Smoother100Waypoints(benchmark::State& state) {
  const SceneFixture f("P1");
  geometry::Path path;
  if (state.range(0) == 0) {
    path = planners::AStarMethod().Solve(f.problem, {}, 1).path;
  } else {
    path = planners::ThetaStarMethod().Solve(f.problem, {}, 1).path;
  }
  planners::SmootherOptions options;
  options.spacing = geometry::PathLength(path) / 99.0;
  planners::SmootherSummary summary;
  for (auto _ : state) {
    auto out = planners::SmoothPath(f.problem, path, options, &summary);
    benchmark::DoNotOptimize(out.size());
  }
  state.counters["waypoints"] = summary.waypoints;
  state.counters["iterations"] = summary.iterations;
  state.counters["fell_back"] = summary.fell_back;
}
BENCHMARK(BM_Smoother100Waypoints)->ArgName("theta")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
