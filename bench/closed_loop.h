#pragma once
/// Closed-loop driving on scenes with moving obstacles (CONTRACTS.md, the run record after "A run
/// on a scene with moving obstacles is executed in closed loop"): a simulator that steps the
/// robot through the exact differential-drive kinematics with the wheel speeds a controller
/// chose, checks every step exactly against the static world and the movers, and measures each
/// decision's wall time. It drives any method through the Method interface: a method that acts
/// step by step through its own controller, a planner through the replanning executor
/// (bench/replanner.h). Neither planners/ nor learners/ includes it (DESIGN.md).

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/closed_loop_options.h"
#include "bench/record.h"
#include "geometry/problem.h"
#include "method/method.h"

namespace planbench::bench {

/// One point of a closed-loop trajectory.
struct TrajectoryPoint {
  geometry::Pose2 pose;
  double t = 0.0;
};

/// How a closed-loop run ended and what it measured.
struct ClosedLoopOutcome {
  enum class End { kGoal, kCollision, kSimTimeout, kWallTimeout };
  End end = End::kSimTimeout;
  std::vector<TrajectoryPoint> trajectory;  ///< the start and every control step's end
  /// The driven path: the trajectory's poses, with points along each arc at most one world unit
  /// apart (CONTRACTS.md, a continuous learner's path).
  geometry::Path path;
  std::optional<double> time_to_goal_s;
  std::string collision_obstacle;  ///< "moving 2", "static 4", "bounds" ("" without collision)
  double collision_t = 0.0;
  /// Least signed distance from the robot's disc to any mover, at every control step and three
  /// instants within it (+infinity without movers).
  double min_separation = 0.0;
  double danger_time_s = 0.0;  ///< time with a separation below safety_distance, at that sampling
  long decisions = 0;
  double decision_mean_s = 0.0, decision_max_s = 0.0;
  long overruns = 0;  ///< decisions that took longer than control_dt (wall time)
  double wall_s = 0.0;
};

/// Drives `controller` on `problem` from its start at t = 0 until the goal, a collision,
/// max_sim_time_s, or `wall_limit_s` of wall time (the run's budget).
ClosedLoopOutcome Simulate(const geometry::Problem& problem, method::Controller& controller,
                           const ClosedLoopOptions& options, double wall_limit_s);

/// Whether the closed loop can drive a method with these capabilities (it acts step by step, or
/// the replanning executor can wrap it).
bool DrivesInClosedLoop(const method::Capabilities& c);
/// "... : the methods that can are astar, theta-star, ..., dwa": why `name` is refused on a
/// scene with moving obstacles.
std::string ClosedLoopRefusal(const std::string& name, const std::string& scene);

/// One closed-loop run of `method` on `problem` (which has movers), its record: MakeRecord's
/// fields with `path` the driven trajectory's, and the closed-loop fields of CONTRACTS.md.
nlohmann::json RunClosedLoop(method::Method& method, const geometry::Problem& problem,
                             const RunSpec& spec, const ClosedLoopOptions& options,
                             method::MethodResult* result = nullptr);

/// Whether a driven trajectory is free of the static and the moving obstacles by the World's
/// exact checks: each step's arc (constant wheel speeds) is recovered from its two poses and
/// checked with IsArcValidAt. On failure `why` says which step and how.
bool TrajectoryIsFree(const geometry::World& world, double wheel_base,
                      const std::vector<TrajectoryPoint>& trajectory, std::string* why);

/// The distance from p to the obstacle's boundary (negative inside): for naming what a robot hit.
double ObstacleDistance(const geometry::Obstacle& o, const geometry::Vec2& p);

}  // namespace planbench::bench
