// Micro-benchmarks of geometry/: the World's queries on the paper's P1 and a real SLAM map, and
// in space and time on D1.
#include <benchmark/benchmark.h>

#include <cmath>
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

// A motion of 10 world units (a second at the robot's top speed) at a random time in [0, 60] s
// against D1's three movers and five boxes: the static check and the exact one in time.
void BM_WorldMotionValidAtD1(benchmark::State& state) {
  const auto scene = planbench::maps::LoadScene("D1");
  const auto world = scene.BuildWorld();
  const auto pts = RandomPoints(scene.bounds, 4096);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> ut(0.0, 60.0), ua(0.0, 2.0 * planbench::geometry::kPi);
  std::vector<double> times(4096), angles(4096);
  for (int k = 0; k < 4096; ++k) times[k] = ut(rng), angles[k] = ua(rng);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 4095;
    const Vec2 a = pts[k];
    const Vec2 b{a.x + 10.0 * std::cos(angles[k]), a.y + 10.0 * std::sin(angles[k])};
    benchmark::DoNotOptimize(
        world->IsMotionValidAt({a.x, a.y, 0}, times[k], {b.x, b.y, 0}, times[k] + 1.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldMotionValidAtD1);

}  // namespace
