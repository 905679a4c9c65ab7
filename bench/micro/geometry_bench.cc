// Micro-benchmarks of geometry/: the World's queries on the paper's P1 and a real SLAM map.
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/world.h"
#include "maps/scene.h"

namespace {
using planbench::geometry::Vec2;

const std::string kShared = PLANBENCH_SHARED_DIR;

std::vector<Vec2> RandomPoints(const planbench::geometry::Bounds& b, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(b.x_min, b.x_max), uy(b.y_min, b.y_max);
  std::vector<Vec2> pts(n);
  for (auto& p : pts) p = {ux(rng), uy(rng)};
  return pts;
}

void RunIsValid(benchmark::State& state, const planbench::maps::Scene& scene) {
  const auto world = scene.BuildWorld();
  const auto pts = RandomPoints(scene.bounds, 4096);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world->IsValid(pts[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WorldIsValidP1(benchmark::State& state) {
  RunIsValid(state, planbench::maps::LoadScene(kShared + "/scenes/P1.yaml"));
}
BENCHMARK(BM_WorldIsValidP1);

void BM_WorldIsValidTurtleBot3(benchmark::State& state) {
  const auto scene = planbench::maps::LoadScene(kShared + "/data/ros/turtlebot3_world.yaml");
  state.counters["boxes"] = static_cast<double>(scene.obstacles.size());
  RunIsValid(state, scene);
}
BENCHMARK(BM_WorldIsValidTurtleBot3);

void BM_WorldClearanceP1(benchmark::State& state) {
  const auto scene = planbench::maps::LoadScene(kShared + "/scenes/P1.yaml");
  const auto world = scene.BuildWorld();
  const auto pts = RandomPoints(scene.bounds, 4096);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world->Clearance(pts[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldClearanceP1);

void BM_WorldMotionValidP1(benchmark::State& state) {
  const auto scene = planbench::maps::LoadScene(kShared + "/scenes/P1.yaml");
  const auto world = scene.BuildWorld();
  const auto pts = RandomPoints(scene.bounds, 4096);
  size_t i = 0;
  for (auto _ : state) {
    const Vec2 a = pts[i & 4095], b = pts[(i + 1) & 4095];
    ++i;
    benchmark::DoNotOptimize(world->IsMotionValid({a.x, a.y, 0}, {b.x, b.y, 0}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldMotionValidP1);

}  // namespace
