// Micro-benchmarks of the closed loop (issue 20): one control step among the crossing scene's
// five movers with the exact check, one dwa decision, one decision of the replanning executor.
#include <benchmark/benchmark.h>

#include <memory>

#include "bench/closed_loop.h"
#include "bench/registry.h"
#include "bench/replanner.h"
#include "geometry/world.h"
#include "maps/scene.h"
#include "planners/reactive/dwa.h"

namespace {

using namespace planbench;

struct Crossing {
  maps::Scene scene = maps::LoadScene("crossing");
  std::shared_ptr<const geometry::World> world = scene.BuildWorld();
  geometry::Problem problem = scene.MakeProblem(world);
};

/// Straight ahead at full speed: the step's cost is the simulator's, not a method's.
class Straight : public method::Controller {
 public:
  geometry::WheelSpeeds Act(const geometry::Pose2&, double) override { return {10.0, 9.0}; }
};

// One control step of 0.1 s from the start among five movers: the decision, the exact arc check
// against the static world and every mover (World::IsArcValidAt), the goal test and the
// separation samples, plus the run's set-up (its first pose checked at t = 0).
void BM_ClosedLoopStepFiveMovers(benchmark::State& state) {
  const Crossing f;
  bench::ClosedLoopOptions o;
  o.max_sim_time_s = o.control_dt;
  Straight straight;
  for (auto _ : state) {
    auto out = bench::Simulate(f.problem, straight, o, 10.0);
    benchmark::DoNotOptimize(out.min_separation);
  }
}
BENCHMARK(BM_ClosedLoopStepFiveMovers)->Unit(benchmark::kMicrosecond);

// The exact check of one 0.1 s arc against the five movers alone, as the step above makes it.
void BM_ArcValidAtFiveMovers(benchmark::State& state) {
  const Crossing f;
  const geometry::DiffDriveModel model(f.problem.robot.wheel_base);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.world->IsArcValidAt(f.problem.start, 5.0, {10.0, 9.0}, 0.1, model));
  }
}
BENCHMARK(BM_ArcValidAtFiveMovers)->Unit(benchmark::kMicrosecond);

// One dwa decision at the crossing's start, at t = 5 s with the movers on their way in: the
// window's 9 x 21 pairs, each predicted over 2 s against the static world and the movers.
void BM_DwaDecision(benchmark::State& state) {
  const Crossing f;
  planners::DwaController dwa(f.problem, planners::DwaOptions{}, 0.1);
  const geometry::Pose2 pose{100, 40, 1.5707963267948966};
  for (auto _ : state) benchmark::DoNotOptimize(dwa.Act(pose, 5.0));
}
BENCHMARK(BM_DwaDecision)->Unit(benchmark::kMicrosecond);

// One decision of the replanning executor with astar when a replan is due (every call, with a
// period of zero): the prediction world, the A* query, the path's shortcut and the tracker.
void BM_ReplanDecisionAStar(benchmark::State& state) {
  const Crossing f;
  std::string error;
  auto astar = bench::MakeMethod("astar", {}, &error);
  bench::ClosedLoopOptions o;
  o.replan_period_s = 1e-9;
  method::Budget budget;
  bench::ReplanningController executor(*astar, f.problem, o, budget, 1);
  const geometry::Pose2 pose{100, 40, 1.5707963267948966};
  double t = 5.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(executor.Act(pose, t));
    t += 1e-6;
  }
}
BENCHMARK(BM_ReplanDecisionAStar)->Unit(benchmark::kMicrosecond);

}  // namespace
