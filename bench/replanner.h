#pragma once
/// The replanning executor: drives a planner (A*, Theta*, OMPL's geometric planners) among moving
/// obstacles by planning again from the current pose, and follows each plan with the tracker.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "bench/closed_loop_options.h"
#include "bench/tracker.h"
#include "geometry/problem.h"
#include "method/method.h"

namespace planbench::geometry {
class World;
}

namespace planbench::bench {

/// A controller that wraps a planner, never a copy of one (DESIGN.md). It plans against the
/// static world and the movers' predicted occupancy, the simplest honest form that lets every
/// existing planner take part: a World whose static obstacles are the scene's plus each mover's
/// shape where it is now (`prediction: current`) and, with `constant_velocity`, copies of it
/// along its straight sweep over horizon_s at most its reach plus the robot's radius apart (so
/// the copies leave no gap the robot could pass). Copies that hold the robot now or cover the
/// goal are left out (the robot must be able to start, and the goal will be free again). It
/// plans every replan_period_s of simulated time, and at once when the plan, followed at top
/// speed for horizon_s, is predicted to touch a mover (checked exactly, with the movers at their
/// measured constant velocities); each call gets replan_time_s of wall time. Where the sweeps
/// leave no way (a mover in a corridor), it plans again with the movers where they are, then
/// against the static world alone, and the robot waits while that plan is predicted to collide.
/// A failed replan keeps the old plan, or stops the robot when there is none.
class ReplanningController : public method::Controller {
 public:
  ReplanningController(method::Method& planner, const geometry::Problem& problem,
                       const ClosedLoopOptions& options, const method::Budget& budget,
                       uint64_t seed);
  ~ReplanningController() override;

  geometry::WheelSpeeds Act(const geometry::Pose2& pose, double t) override;

  /// replans, failed_replans, predicted_collisions, waits (control steps): for the record's
  /// `extra`.
  std::map<std::string, double> Stats() const;

 private:
  /// The movers as predicted from time t: a World of no static obstacles whose movers start
  /// where the real ones are at t and go on at their measured velocities (or stand still).
  std::unique_ptr<geometry::World> Predicted(double t) const;
  bool PlanPredictedToCollide(const geometry::Pose2& pose, double t) const;
  bool Replan(const geometry::Pose2& pose, double t);

  method::Method& planner_;
  const geometry::Problem& problem_;
  ClosedLoopOptions options_;
  method::Budget budget_;
  uint64_t seed_;
  PurePursuit tracker_;
  double last_replan_ = -1e300;
  long replans_ = 0, failed_ = 0, predicted_collisions_ = 0, waits_ = 0;
};

}  // namespace planbench::bench
