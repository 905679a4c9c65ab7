#include "planners/sampling/control_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "geometry/diff_drive.h"
#include "geometry/metrics.h"
#include "geometry/world.h"
#include "method/stopwatch.h"
#include "planners/sampling/ompl_support.h"

namespace planbench::planners {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
using method::Status;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A state is an SE(2) pose and an odometer: the arc length driven since the start. The odometer
// has weight 0 in the state distance (nearest neighbours, SST's radii see only the pose); it
// makes the cost of a motion, which OMPL 1.5's objectives compute from its two end states alone,
// the exact arc length of the control between them.
ob::StateSpacePtr MakeStateSpace(const geometry::World& world) {
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  sampling::SetCentreBounds(world, &bounds);
  se2->setBounds(bounds);
  auto odometer = std::make_shared<ob::RealVectorStateSpace>(1);
  odometer->setBounds(0.0, 1e9);  // finite: distances square differences (times weight 0)
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(odometer, 0.0);
  space->lock();
  return space;
}

const ob::SE2StateSpace::StateType* Se2(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}

double& Odometer(ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
}

double Odometer(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
}

geometry::Pose2 PoseOf(const ob::State* s) {
  const auto* se2 = Se2(s);
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

void SetPose(ob::State* s, const geometry::Pose2& p, double odometer) {
  auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
  se2->setXY(p.x, p.y);
  se2->setYaw(std::isnan(p.theta) ? p.theta : geometry::WrapAngle(p.theta));
  Odometer(s) = odometer;
}

geometry::WheelSpeeds SpeedsOf(const oc::Control* c) {
  const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
  return {u[0], u[1]};
}

class PoseValidityChecker : public ob::StateValidityChecker {
 public:
  PoseValidityChecker(const ob::SpaceInformationPtr& si, const geometry::World& world)
      : ob::StateValidityChecker(si), world_(world) {}
  // A NaN position (a step whose arc collides, see ArcPropagator) is invalid: IsValid rejects it.
  bool isValid(const ob::State* s) const override { return world_.IsValid(PoseOf(s)); }

 private:
  const geometry::World& world_;
};

/// The exact differential-drive arc. OMPL's control layer validates only the state at the end of
/// each propagation step, so the propagator sweeps the step's arc itself (World::IsArcValid) and
/// reports a colliding step by returning a NaN position, which the validity checker rejects:
/// propagateWhileValid then stops before that step and keeps the last valid state. Past the
/// deadline every step is reported so: OMPL propagates a control for all its steps without
/// asking the termination condition, and a control that never meets an obstacle (a turn on the
/// spot, a small circle) held for a large max_steps would otherwise run on far past the budget.
class ArcPropagator : public oc::StatePropagator {
 public:
  ArcPropagator(const oc::SpaceInformationPtr& si, const geometry::World& world,
                const geometry::DiffDriveModel& model,
                sampling::AnytimeMonitor::Clock::time_point deadline)
      : oc::StatePropagator(si), world_(world), model_(model), deadline_(deadline) {}

  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const geometry::Pose2 start = PoseOf(state);
    const geometry::WheelSpeeds u = SpeedsOf(control);
    if (duration > 0.0 && sampling::AnytimeMonitor::Clock::now() < deadline_ &&
        world_.IsArcValid(start, u, duration, model_)) {
      const double arc = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * duration;
      SetPose(result, model_.Propagate(start, u, duration), Odometer(state) + arc);
    } else {
      SetPose(result, {kNaN, kNaN, 0.0}, kNaN);
    }
  }
  bool canPropagateBackward() const override { return false; }

 private:
  const geometry::World& world_;
  const geometry::DiffDriveModel& model_;
  sampling::AnytimeMonitor::Clock::time_point deadline_;
};

/// The goal disc, heading free. Sampleable (uniform valid positions in the disc, uniform
/// heading) so that the planners' goal bias can steer towards it.
class GoalDisc : public ob::GoalSampleableRegion {
 public:
  GoalDisc(const ob::SpaceInformationPtr& si, const geometry::World& world, geometry::Vec2 centre,
           double tolerance)
      : ob::GoalSampleableRegion(si), world_(world), centre_(centre) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* s) const override {
    return geometry::Distance(PoseOf(s).position(), centre_);
  }
  void sampleGoal(ob::State* s) const override {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double r = threshold_ * std::sqrt(rng_.uniform01());
      const double a = rng_.uniformReal(-geometry::kPi, geometry::kPi);
      const geometry::Pose2 p{centre_.x + r * std::cos(a), centre_.y + r * std::sin(a),
                              rng_.uniformReal(-geometry::kPi, geometry::kPi)};
      if (world_.IsValid(p)) {
        SetPose(s, p, 0.0);
        return;
      }
    }
    SetPose(s, {centre_.x, centre_.y, rng_.uniformReal(-geometry::kPi, geometry::kPi)}, 0.0);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  const geometry::World& world_;
  geometry::Vec2 centre_;
  mutable ompl::RNG rng_;  // created after OmplRun seeded OMPL: reproducible
};

/// Arc length: the odometer's advance over a motion (exact for any control duration); the
/// chord is the admissible heuristic.
class ArcLengthObjective : public ob::PathLengthOptimizationObjective {
 public:
  using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(std::abs(Odometer(s2) - Odometer(s1)));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(geometry::Distance(PoseOf(s1), PoseOf(s2)));
  }
};

// Appends the arc from `from` (excluded) to the pose after `duration`, sampled every `n`-th of
// it; a chord that the World rejects (it can cut inside a valid arc by the arc's sagitta) is
// split until its chords are valid, up to a resolution far below any clearance that matters.
bool AppendArc(const geometry::World& world, const geometry::DiffDriveModel& model,
               const geometry::Pose2& from, geometry::WheelSpeeds u, double t0, double t1,
               geometry::Path* path, int depth = 0) {
  const geometry::Pose2 a = model.Propagate(from, u, t0), b = model.Propagate(from, u, t1);
  if (world.IsMotionValid(a, b)) {
    path->push_back({b.x, b.y, geometry::WrapAngle(b.theta)});
    return true;
  }
  if (depth >= 16) return false;
  const double tm = 0.5 * (t0 + t1);
  return AppendArc(world, model, from, u, t0, tm, path, depth + 1) &&
         AppendArc(world, model, from, u, tm, t1, path, depth + 1);
}

}  // namespace

std::string ControlPlannerOptions::Validate() const {
  if (max_steps < min_steps) {
    return "max_steps (" + std::to_string(max_steps) + ") must be >= min_steps (" +
           std::to_string(min_steps) + ")";
  }
  // OMPL's control SpaceInformation::setup() replaces a propagation step below machine epsilon
  // by one of its own, which the record would not show.
  if (step < std::numeric_limits<double>::epsilon()) {
    return "step must be at least machine epsilon (2.2e-16 s), below which OMPL substitutes "
           "its own propagation step";
  }
  return "";
}

OmplControlMethod::OmplControlMethod(ControlPlanner planner) : planner_(planner) {
  const auto positive = method::Above(0.0);
  params().Declare("step", &options_.step, "propagation step, seconds", positive);
  params().Declare("min_steps", &options_.min_steps, "fewest steps a control is held",
                   method::IntAtLeast(1));
  params().Declare("max_steps", &options_.max_steps, "most steps a control is held",
                   method::IntAtLeast(1));
  params().Declare("goal_bias", &options_.goal_bias, "probability of sampling the goal disc",
                   method::Within(0.0, 1.0));
  if (planner_ == ControlPlanner::kSst) {
    params().Declare("selection_radius", &options_.selection_radius,
                     "SST's best-near selection radius, in robot radii (SE(2) distance)", positive);
    params().Declare("pruning_radius", &options_.pruning_radius,
                     "SST's witness (pruning) radius, in robot radii (SE(2) distance)", positive);
    params().Declare("stop_on_first_solution", &options_.stop_on_first_solution,
                     "stop at the first solution instead of improving it until the budget ends");
  } else {
    // OMPL tries all of an extension's controls without looking at the termination condition;
    // past the deadline each costs a sample and a distance (the propagator refuses every step),
    // so a bound keeps one extension short: 10^9 controls ran for more than 30 s.
    params().Declare("control_samples", &options_.control_samples,
                     "random controls tried per extension; the one ending nearest the sample wins",
                     method::IntWithin(1, 100000));
    params().Declare("intermediate_states", &options_.intermediate_states,
                     "add the state after every propagation step to the tree");
  }
}

method::Capabilities OmplControlMethod::capabilities() const {
  method::Capabilities c;
  c.kinematic = true;
  c.optimizing = c.anytime = planner_ == ControlPlanner::kSst;
  return c;
}

method::MethodResult OmplControlMethod::Solve(const geometry::Problem& problem,
                                              const method::Budget& budget, uint64_t seed) {
  const sampling::OmplRun run(seed);
  const method::Stopwatch clock;
  const geometry::World& world = *problem.world;
  const geometry::DiffDriveModel model(problem.robot.wheel_base);
  method::MethodResult result;
  result.extra["ompl_seed"] = run.ompl_seed();
  if (!sampling::EndsAreValid(problem, &result)) {
    result.planning_time_s = clock.Seconds();
    return result;
  }
  const double v_max = problem.robot.max_wheel_speed;
  const ob::StateSpacePtr space = MakeStateSpace(world);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cbounds(2);
  cbounds.setLow(-v_max);
  cbounds.setHigh(v_max);
  cspace->setBounds(cbounds);
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  si->setStateValidityChecker(std::make_shared<PoseValidityChecker>(si, world));
  const auto deadline = method::DeadlineAfter(clock.start(), budget.time_limit_s);
  si->setStatePropagator(std::make_shared<ArcPropagator>(si, world, model, deadline));
  si->setPropagationStepSize(options_.step);
  si->setMinMaxControlDuration(static_cast<unsigned>(options_.min_steps),
                               static_cast<unsigned>(options_.max_steps));
  const unsigned k = static_cast<unsigned>(options_.control_samples);
  si->setDirectedControlSamplerAllocator([k](const oc::SpaceInformation* s) {
    auto sampler = std::make_shared<oc::SimpleDirectedControlSampler>(s, k);
    return sampler;
  });
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  SetPose(start.get(), problem.start, 0.0);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<GoalDisc>(si, world, problem.goal, problem.goal_tolerance));
  pdef->setOptimizationObjective(std::make_shared<ArcLengthObjective>(si));

  ob::PlannerPtr planner;
  if (planner_ == ControlPlanner::kSst) {
    auto p = std::make_shared<oc::SST>(si);
    p->setGoalBias(options_.goal_bias);
    p->setSelectionRadius(options_.selection_radius * world.robot_radius());
    p->setPruningRadius(options_.pruning_radius * world.robot_radius());
    planner = p;
  } else {
    auto p = std::make_shared<oc::RRT>(si);
    p->setGoalBias(options_.goal_bias);
    p->setIntermediateStates(options_.intermediate_states);
    planner = p;
  }
  planner->setProblemDefinition(pdef);

  // SST stops at its first solution inside OMPL when the objective's threshold accepts any
  // finite cost (its `sufficientlyShort`), so that the same seed runs the same iterations;
  // a clock-driven stop would end after a varying number of them.
  const bool stop_on_first = options_.stop_on_first_solution && planner_ == ControlPlanner::kSst;
  if (stop_on_first) {
    pdef->getOptimizationObjective()->setCostThreshold(
        ob::Cost(std::numeric_limits<double>::infinity()));
  }
  sampling::AnytimeMonitor monitor(clock.start(), budget.time_limit_s, nullptr);
  monitor.LimitIterations(budget.iterations);
  auto cost_of = [&](const oc::PathControl& path) {
    double cost = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      cost += pdef->getOptimizationObjective()
                  ->motionCost(path.getState(i), path.getState(i + 1))
                  .value();
    }
    return cost;
  };
  // The exact solution of least objective cost (arc length) among those published so far.
  // OMPL orders a problem's solutions by whether they meet the objective's threshold and then
  // by PathControl::length(), the controls' total duration, not by the objective: its first
  // solution is not always the shortest trajectory (a run reported a best cost of 530.9 and
  // returned a path of 531.7). Each published path is costed once.
  ob::PathPtr best_path;
  double best_cost = std::numeric_limits<double>::infinity();
  std::set<const ob::Path*> costed;
  auto solution_cost = [&] {
    for (const auto& solution : pdef->getSolutions()) {
      if (solution.approximate_ || !costed.insert(solution.path_.get()).second) continue;
      const double cost = cost_of(*solution.path_->as<oc::PathControl>());
      if (cost < best_cost) {
        best_cost = cost;
        best_path = solution.path_;
      }
    }
    return best_cost;
  };
  ob::PlannerStatus status = ob::PlannerStatus::CRASH;
  try {
    planner->setup();
    if (planner_ == ControlPlanner::kRrt || stop_on_first) {
      // One solve: SST publishes its solution when solve() returns, which it does at the first.
      status =
          planner->solve(ob::PlannerTerminationCondition([&] { return monitor.ShouldStop(); }));
      if (stop_on_first && pdef->hasExactSolution()) monitor.Report(solution_cost());
    } else {
      // OMPL 1.5's SST neither exposes its best cost nor calls back on improvements, and it
      // publishes its solution only when solve() returns. It keeps its tree between calls, so
      // it runs in short slices and the best exact solution is read after each one. On a
      // budget of iterations a slice is a count of them, so that the same solutions are
      // published whatever the machine's speed.
      constexpr double kSlice = 0.005;
      constexpr long kSliceIterations = 500;
      while (!monitor.ShouldStop(false)) {
        const double slice_end = monitor.Elapsed() + kSlice;
        const long slice_calls = monitor.calls() + kSliceIterations;
        const bool by_work = budget.iterations > 0;
        status = planner->solve(ob::PlannerTerminationCondition([&] {
          return monitor.ShouldStop() ||
                 (by_work ? monitor.calls() >= slice_calls : monitor.Elapsed() >= slice_end);
        }));
        if (pdef->hasExactSolution()) monitor.Report(solution_cost());
      }
      if (pdef->hasExactSolution()) status = ob::PlannerStatus::EXACT_SOLUTION;
    }
  } catch (const ompl::Exception& e) {
    result.note = std::string("OMPL: ") + e.what();
  }
  const double solve_s = clock.Seconds();
  sampling::SetStatusFromOmpl(status, *pdef, &result);
  const bool exact = result.status == Status::kExact;

  double final_cost = std::numeric_limits<double>::infinity();
  if (exact) solution_cost();  // solutions published by the last solve()
  if (exact && !best_path) {
    result.status = Status::kCrash;
    result.note = "OMPL reported an exact solution but published none";
  } else if (exact) {
    const auto& solution = *best_path->as<oc::PathControl>();
    geometry::Path path{problem.start};
    bool ok = true;
    for (std::size_t i = 0; ok && i + 1 < solution.getStateCount(); ++i) {
      const geometry::Pose2 from = PoseOf(solution.getState(i));
      const geometry::WheelSpeeds u = SpeedsOf(solution.getControl(i));
      const double duration = solution.getControlDuration(i);
      const double arc = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * duration;
      const int steps = std::max(1, static_cast<int>(std::lround(duration / options_.step)));
      const int n = std::max(steps, static_cast<int>(std::ceil(arc / 1.0)));
      for (int j = 0; ok && j < n; ++j) {
        ok = AppendArc(world, model, from, u, duration * j / n, duration * (j + 1) / n, &path);
      }
    }
    if (ok && geometry::CheckSolutionPath(problem, path).valid()) {
      result.path = std::move(path);
      final_cost = best_cost;  // the objective's (arc length), as reported in progress
      result.extra["controls"] = static_cast<double>(solution.getControlCount());
    } else {
      result.status = Status::kCrash;
      result.note = "the densely sampled trajectory failed the World's re-check";
    }
  }
  monitor.Finish(final_cost, solve_s, &result);
  result.planning_time_s = clock.Seconds();
  return result;
}

}  // namespace planbench::planners
