#include "planners/sampling/geometric_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "geometry/metrics.h"
#include "geometry/world.h"
#include "method/stopwatch.h"
#include "planners/sampling/ompl_support.h"

namespace planbench::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using method::Status;

geometry::Pose2 PoseOf(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], 0.0};
}

/// States are valid exactly when the World says so; clearance is the World's signed clearance.
class WorldValidityChecker : public ob::StateValidityChecker {
 public:
  WorldValidityChecker(const ob::SpaceInformationPtr& si, const geometry::World& world)
      : ob::StateValidityChecker(si), world_(world) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* s) const override { return world_.IsValid(PoseOf(s)); }
  double clearance(const ob::State* s) const override {
    return world_.Clearance(PoseOf(s).position());
  }

 private:
  const geometry::World& world_;
};

/// Straight motions are checked by World::IsMotionValid, the exact swept-disc test (nothing is
/// sampled, so it cannot miss a collision), instead of OMPL's default of checking states at a
/// fixed resolution.
class WorldMotionValidator : public ob::MotionValidator {
 public:
  WorldMotionValidator(const ob::SpaceInformationPtr& si, const geometry::World& world)
      : ob::MotionValidator(si), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = world_.IsMotionValid(PoseOf(s1), PoseOf(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  // The last valid state is found by bisection on the fraction t of the motion, to within an
  // 80th of the robot radius: the prefix s1 -> s(t_lo) is always a verified valid motion, so
  // lastValid never lies past a collision.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const geometry::Pose2 a = PoseOf(s1), b = PoseOf(s2);
    auto at = [&](double t) {
      return geometry::Pose2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), 0.0};
    };
    const double length = geometry::Distance(a, b);
    const double resolution = world_.robot_radius() / 80.0;
    double lo = 0.0, hi = 1.0;
    if (world_.IsValid(a) && length > 0.0) {
      while ((hi - lo) * length > resolution) {
        const double mid = 0.5 * (lo + hi);
        (world_.IsMotionValid(a, at(mid)) ? lo : hi) = mid;
      }
    }
    if (last_valid.first != nullptr) {
      si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    }
    last_valid.second = lo;
    return false;
  }

 private:
  const geometry::World& world_;
};

/// The goal disc of setStartAndGoalStates, for PRM*: once the budget has ended it calls no
/// start-goal pair valid, so that PRM::solve skips its approximate solution, an A* over the
/// whole roadmap after the deadline (30-100 ms past a 0.2 s budget on an unreachable goal of
/// P1's size, more on larger roadmaps). planbench never returns approximate paths anyway.
class DeadlineGoal : public ob::GoalState {
 public:
  DeadlineGoal(const ob::SpaceInformationPtr& si, std::function<bool()> expired)
      : ob::GoalState(si), expired_(std::move(expired)) {}
  bool isStartGoalPairValid(const ob::State* /*goal*/, const ob::State* /*start*/) const override {
    return !expired_();
  }

 private:
  std::function<bool()> expired_;
};

bool IsAnytime(GeometricPlanner p) {
  switch (p) {
    case GeometricPlanner::kRrt:
    case GeometricPlanner::kRrtConnect:
    case GeometricPlanner::kFmt:
      return false;
    default:
      return true;
  }
}

bool HasRange(GeometricPlanner p) {
  return p == GeometricPlanner::kRrt || p == GeometricPlanner::kRrtConnect ||
         p == GeometricPlanner::kRrtStar || p == GeometricPlanner::kInformedRrtStar;
}

bool HasGoalBias(GeometricPlanner p) {
  return p == GeometricPlanner::kRrt || p == GeometricPlanner::kRrtStar ||
         p == GeometricPlanner::kInformedRrtStar;
}

bool HasRewireFactor(GeometricPlanner p) {
  return p == GeometricPlanner::kRrtStar || p == GeometricPlanner::kInformedRrtStar ||
         p == GeometricPlanner::kBitStar || p == GeometricPlanner::kAbitStar ||
         p == GeometricPlanner::kFmt;
}

bool HasBatches(GeometricPlanner p) {
  return p == GeometricPlanner::kBitStar || p == GeometricPlanner::kAbitStar;
}

/// The range the planner used (its default is set in setup()), for those that have one. Read
/// through the typed getter, not OMPL's ParamSet: getParam formats the value with a
/// std::stringstream in the classic locale (ompl::toString), whose first use in a process cost
/// 0.2-0.5 ms of every cold query's planning time (a third of rrt-connect's first solution on
/// P1; scripts/cold-overhead).
std::optional<double> RangeOf(const ob::Planner& planner) {
  if (const auto* p = dynamic_cast<const og::RRT*>(&planner)) return p->getRange();
  if (const auto* p = dynamic_cast<const og::RRTConnect*>(&planner)) return p->getRange();
  if (const auto* p = dynamic_cast<const og::RRTstar*>(&planner)) return p->getRange();
  return std::nullopt;
}

geometry::Path ToPath(const og::PathGeometric& p, const geometry::Problem& problem) {
  geometry::Path path;
  for (std::size_t i = 0; i < p.getStateCount(); ++i) path.push_back(PoseOf(p.getState(i)));
  // OMPL's first state is a copy of the start; make it the start itself, heading included.
  if (!path.empty() && geometry::Distance(path.front(), problem.start) <= 1e-9) {
    path.front() = problem.start;
  }
  geometry::AssignSegmentHeadings(path);
  return path;
}

}  // namespace

OmplGeometricMethod::OmplGeometricMethod(GeometricPlanner planner) : planner_(planner) {
  if (HasRange(planner_)) {
    params().Declare("range", &options_.range,
                     "longest tree extension in world units (0: OMPL's default, a fifth of the "
                     "space's diagonal)",
                     method::AtLeast(0.0));
  }
  if (HasGoalBias(planner_)) {
    params().Declare("goal_bias", &options_.goal_bias, "probability of sampling the goal",
                     method::Within(0.0, 1.0));
  }
  if (HasRewireFactor(planner_)) {
    params().Declare("rewire_factor", &options_.rewire_factor,
                     planner_ == GeometricPlanner::kFmt
                         ? "multiplier of FMT*'s connection radius"
                         : "multiplier of the rewiring radius (k-nearest) over its optimal bound",
                     method::Above(0.0));
  }
  if (HasBatches(planner_)) {
    // BIT* and ABIT* draw a whole batch without looking at the termination condition (about
    // 10 us a sample on P3: 10^5 samples end a 0.2 s budget after 1.1 s, and 2 * 10^9 throw
    // std::bad_alloc out of OMPL), so a batch is bounded where that stays a fraction of a run.
    params().Declare("samples_per_batch", &options_.samples_per_batch, "samples added per batch",
                     method::IntWithin(1, 100000));
    // OMPL 1.5's pruning removes samples from its GNAT one by one, each removal past a cache
    // rebuilding the whole structure, and looks at no termination condition meanwhile: 100-270
    // ms in one step on MovingAI's Berlin, so 0.2 s budgets ended after 0.37 s. Off, no wait
    // between two looks at the condition lasted 5 ms in 1 s runs on Berlin and P3, and the paths
    // were as short.
    params().Declare("prune", &options_.prune,
                     "OMPL's graph pruning (off: it cannot be interrupted, 0.1-0.3 s a prune on "
                     "a 256 x 256 map)");
  }
  if (planner_ == GeometricPlanner::kFmt) {
    params().Declare("num_samples", &options_.num_samples, "samples of FMT*'s first batch",
                     method::IntAtLeast(1));
  }
  params().Declare("simplify", &options_.simplify,
                   "shortcut the solution with OMPL's PathSimplifier (re-checked by the World)");
  if (IsAnytime(planner_)) {
    params().Declare("stop_on_first_solution", &options_.stop_on_first_solution,
                     "stop at the first solution instead of improving it until the budget ends");
  }
}

std::string OmplGeometricMethod::name() const {
  switch (planner_) {
    case GeometricPlanner::kRrt:
      return "rrt";
    case GeometricPlanner::kRrtConnect:
      return "rrt-connect";
    case GeometricPlanner::kRrtStar:
      return "rrt-star";
    case GeometricPlanner::kInformedRrtStar:
      return "informed-rrt-star";
    case GeometricPlanner::kPrmStar:
      return "prm-star";
    case GeometricPlanner::kBitStar:
      return "bit-star";
    case GeometricPlanner::kAbitStar:
      return "abit-star";
    case GeometricPlanner::kFmt:
      return "fmt";
  }
  return "?";
}

method::Capabilities OmplGeometricMethod::capabilities() const {
  method::Capabilities c;
  c.anytime = IsAnytime(planner_);
  c.optimizing = c.anytime || planner_ == GeometricPlanner::kFmt;
  c.scheduler_dependent = planner_ == GeometricPlanner::kPrmStar;
  c.replans = true;  // the closed loop replans it from the current pose
  return c;
}

method::MethodResult OmplGeometricMethod::Solve(const geometry::Problem& problem,
                                                const method::Budget& budget, uint64_t seed) {
  const sampling::OmplRun run(seed);  // before any OMPL object exists
  const method::Stopwatch clock;
  const geometry::World& world = *problem.world;
  method::MethodResult result;
  result.extra["ompl_seed"] = run.ompl_seed();
  if (!sampling::EndsAreValid(problem, &result)) {
    result.planning_time_s = clock.Seconds();
    return result;
  }

  // The plane, bounded by the centres that keep the disc inside the world.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  sampling::SetCentreBounds(world, &bounds);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world));
  si->setMotionValidator(std::make_shared<WorldMotionValidator>(si, world));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = problem.start.x;
  start[1] = problem.start.y;
  goal[0] = problem.goal.x;
  goal[1] = problem.goal.y;
  const double time_limit_s = budget.time_limit_s;
  if (planner_ == GeometricPlanner::kPrmStar) {
    pdef->addStartState(start);
    auto disc = std::make_shared<DeadlineGoal>(
        si, [clock, time_limit_s] { return clock.Passed(time_limit_s); });
    disc->setState(goal);
    disc->setThreshold(problem.goal_tolerance);
    pdef->setGoal(disc);
  } else {
    pdef->setStartAndGoalStates(start, goal, problem.goal_tolerance);
  }
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner;
  switch (planner_) {
    case GeometricPlanner::kRrt: {
      auto p = std::make_shared<og::RRT>(si);
      if (options_.range > 0.0) p->setRange(options_.range);
      p->setGoalBias(options_.goal_bias);
      planner = p;
      break;
    }
    case GeometricPlanner::kRrtConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      if (options_.range > 0.0) p->setRange(options_.range);
      planner = p;
      break;
    }
    case GeometricPlanner::kRrtStar:
    case GeometricPlanner::kInformedRrtStar: {
      std::shared_ptr<og::RRTstar> p;
      if (planner_ == GeometricPlanner::kRrtStar) {
        p = std::make_shared<og::RRTstar>(si);
      } else {
        p = std::make_shared<og::InformedRRTstar>(si);
      }
      if (options_.range > 0.0) p->setRange(options_.range);
      p->setGoalBias(options_.goal_bias);
      p->setRewireFactor(options_.rewire_factor);
      planner = p;
      break;
    }
    case GeometricPlanner::kPrmStar:
      planner = std::make_shared<og::PRMstar>(si);
      break;
    case GeometricPlanner::kBitStar:
    case GeometricPlanner::kAbitStar: {
      // OMPL reserves the plain names for the r-disc variants; the defaults are k-nearest.
      std::shared_ptr<og::BITstar> p;
      if (planner_ == GeometricPlanner::kBitStar) {
        p = std::make_shared<og::BITstar>(si, "kBITstar");
      } else {
        p = std::make_shared<og::ABITstar>(si, "kABITstar");
      }
      p->setSamplesPerBatch(static_cast<unsigned int>(options_.samples_per_batch));
      p->setPruning(options_.prune);
      p->setRewireFactor(options_.rewire_factor);
      planner = p;
      break;
    }
    case GeometricPlanner::kFmt: {
      auto p = std::make_shared<og::FMT>(si);
      p->setNumSamples(static_cast<unsigned int>(options_.num_samples));
      p->setRadiusMultiplier(options_.rewire_factor);
      planner = p;
      break;
    }
  }
  planner->setProblemDefinition(pdef);

  std::function<double()> best_cost;
  const auto& properties = planner->getPlannerProgressProperties();
  for (const auto& [key, fn] : properties) {
    if (IsAnytime(planner_) && key.rfind("best cost", 0) == 0) {
      best_cost = [fn = fn] { return std::strtod(fn().c_str(), nullptr); };
    }
  }
  // The first solution ends the run inside OMPL, where the planners evaluate it, not at the
  // monitor's next poll of a clock: an objective whose threshold every finite cost satisfies
  // makes RRT*, Informed RRT*, BIT* and PRM*'s solution check stop as soon as they hold a
  // solution (OMPL's `opt_->isSatisfied(bestCost_)`), and exactSolnPlannerTerminationCondition
  // catches a planner that publishes its solution during solve(). With the same seed the same
  // iterations then run, so the same path comes back (PRM* aside: its roadmap and its solution
  // check are two threads).
  const bool stop_on_first = options_.stop_on_first_solution && IsAnytime(planner_);
  if (stop_on_first) {
    pdef->getOptimizationObjective()->setCostThreshold(
        ob::Cost(std::numeric_limits<double>::infinity()));
  }
  sampling::AnytimeMonitor monitor(clock.start(), budget.time_limit_s, best_cost);
  monitor.LimitIterations(budget.iterations);
  const ob::PlannerTerminationCondition deadline([&monitor] { return monitor.ShouldStop(); });
  const ob::PlannerTerminationCondition ptc =
      stop_on_first ? ob::plannerOrTerminationCondition(
                          deadline, ob::exactSolnPlannerTerminationCondition(pdef))
                    : deadline;
  ob::PlannerStatus status = ob::PlannerStatus::CRASH;
  try {
    planner->setup();
    status = planner->solve(ptc);
  } catch (const ompl::Exception& e) {
    result.note = std::string("OMPL: ") + e.what();
  }
  const double solve_s = clock.Seconds();
  if (const auto range = RangeOf(*planner)) result.extra["range"] = *range;
  for (const auto& [key, fn] : properties) {
    if (key.rfind("iterations", 0) == 0)
      result.extra["iterations"] = std::strtod(fn().c_str(), nullptr);
  }
  sampling::SetStatusFromOmpl(status, *pdef, &result);
  if (result.status == Status::kExact) {
    const auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    result.path = ToPath(solution, problem);
    if (!geometry::CheckSolutionPath(problem, result.path).valid()) {
      result.status = Status::kCrash;
      result.path.clear();
      result.note = "the planner's path failed the World's re-check";
    } else if (options_.simplify) {
      og::PathGeometric shorter(solution);
      og::PathSimplifier(si, pdef->getGoal()).simplifyMax(shorter);
      geometry::Path simplified = ToPath(shorter, problem);
      if (geometry::CheckSolutionPath(problem, simplified).valid()) {
        result.extra["unsimplified_length"] = geometry::PathLength(result.path);
        result.path = std::move(simplified);
      } else {
        result.note = "the simplified path failed the World's re-check; the planner's path kept";
      }
    }
  }
  const double final_cost = result.extra.count("unsimplified_length")
                                ? result.extra["unsimplified_length"]
                                : (result.path.empty() ? std::numeric_limits<double>::infinity()
                                                       : geometry::PathLength(result.path));
  monitor.Finish(final_cost, solve_s, &result);
  result.planning_time_s = clock.Seconds();
  if (!IsAnytime(planner_) && !result.path.empty()) result.convergence_time_s = solve_s;
  return result;
}

}  // namespace planbench::planners
