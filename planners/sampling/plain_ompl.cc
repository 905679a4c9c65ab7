#include "planners/sampling/plain_ompl.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <limits>

#include "geometry/world.h"
#include "planners/sampling/ompl_support.h"

namespace planbench::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

geometry::Pose2 At(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], 0.0};
}

class Checker : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, const geometry::World& world)
      : ob::StateValidityChecker(si), world_(world) {}
  bool isValid(const ob::State* s) const override { return world_.IsValid(At(s)); }

 private:
  const geometry::World& world_;
};

class Validator : public ob::MotionValidator {
 public:
  Validator(const ob::SpaceInformationPtr& si, const geometry::World& world)
      : ob::MotionValidator(si), world_(world) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return world_.IsMotionValid(At(a), At(b));
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last) const override {
    last.second = 0.0;  // RRT* never asks; a plain program need not bisect
    return checkMotion(a, b);
  }

 private:
  const geometry::World& world_;
};

}  // namespace

geometry::Path PlainOmplFirstSolution(const geometry::Problem& problem, GeometricPlanner planner,
                                      const GeometricPlannerOptions& options, uint64_t seed,
                                      double time_limit_s) {
  const sampling::OmplRun run(seed);  // the same seeding as the adapter, so the same samples
  const geometry::World& world = *problem.world;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  sampling::SetCentreBounds(world, &bounds);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Checker>(si, world));
  si->setMotionValidator(std::make_shared<Validator>(si, world));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = problem.start.x;
  start[1] = problem.start.y;
  goal[0] = problem.goal.x;
  goal[1] = problem.goal.y;
  pdef->setStartAndGoalStates(start, goal, problem.goal_tolerance);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);
  ob::PlannerPtr p;
  if (planner == GeometricPlanner::kRrtConnect) {
    auto connect = std::make_shared<og::RRTConnect>(si);
    if (options.range > 0.0) connect->setRange(options.range);
    p = connect;
  } else {
    std::shared_ptr<og::RRTstar> star;
    if (planner == GeometricPlanner::kInformedRrtStar) {
      star = std::make_shared<og::InformedRRTstar>(si);
    } else {
      star = std::make_shared<og::RRTstar>(si);
    }
    if (options.range > 0.0) star->setRange(options.range);
    star->setGoalBias(options.goal_bias);
    star->setRewireFactor(options.rewire_factor);
    p = star;
  }
  p->setProblemDefinition(pdef);
  p->setup();
  geometry::Path path;
  // The unthreaded timed condition (solve(double) starts a timer thread for a second or more).
  if (p->solve(ob::timedPlannerTerminationCondition(time_limit_s)) ==
      ob::PlannerStatus::EXACT_SOLUTION) {
    const auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
      path.push_back(At(solution.getState(i)));
    }
  }
  return path;
}

}  // namespace planbench::planners
