#pragma once
/// The scripted low level of `hrl-ddpg` (`low_level=scripted`): a geometric turn-then-drive
/// controller on the exact arcs of geometry/diff_drive.h. It turns in place toward the waypoint
/// at full wheel speed, then drives straight to it at full speed, each control step one
/// constant-wheel-speed arc (a turn in place checked by World::IsArcValid, a straight drive, the
/// arc's degenerate case, by World::IsMotionValid); the last step of each phase runs at the
/// speed that ends it exactly, so it arrives on the waypoint (within any tolerance). It is an
/// ablation baseline for the learned ddpg controller, and what the high level is tested with.

#include <string>

#include "learners/hrl/waypoint_controller.h"

namespace planbench::learners {

/// Turn in place, then drive straight; no learning, no state between calls.
class ScriptedWaypointController : public WaypointController {
 public:
  /// `dt`: seconds of one control step (> 0); the default is the ddpg environment's, so that
  /// control steps compare between the low levels.
  explicit ScriptedWaypointController(double dt = 0.5) : dt_(dt) {}

  HopResult Drive(const geometry::Problem& problem, const geometry::Pose2& from,
                  const geometry::Vec2& waypoint, double tolerance, long max_steps,
                  geometry::Path* trace) const override;
  double dt() const override { return dt_; }
  std::string Describe() const override;

 private:
  double dt_;
};

}  // namespace planbench::learners
