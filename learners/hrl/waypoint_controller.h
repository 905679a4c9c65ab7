#pragma once
/// The low level of `hrl-ddpg` (issue 11): what drives the robot from its pose to the waypoint
/// that the high level chose, with wheel speeds through the exact arcs of geometry/diff_drive.h.
/// The high level (learners/hrl) sees only this interface; the goal-conditioned ddpg controller
/// (learners/hrl/hop_controller.h, built on learners/ddpg's agent) and any other low level
/// implement it.

#include <string>

#include "geometry/pose.h"
#include "geometry/problem.h"

namespace planbench::learners {

/// How one option (a hop to a waypoint) ended.
enum class HopOutcome {
  kArrived,    ///< within the tolerance of the waypoint
  kCollision,  ///< the next arc would collide: it is not driven, the episode fails
  kTimeout,    ///< max_steps control steps without arriving
};

/// One hop's account.
struct HopResult {
  HopOutcome outcome = HopOutcome::kTimeout;
  long steps = 0;        ///< control steps driven (each of the controller's dt)
  double length = 0.0;   ///< world units driven
  double turning = 0.0;  ///< radians of heading change, summed in absolute value
  geometry::Pose2 end;   ///< the pose where the hop ended
};

/// Drives to a waypoint. Implementations hold no episode state between calls, so one
/// controller serves every hop of every episode; Drive is const and may be called from
/// several threads at once on different problems.
class WaypointController {
 public:
  virtual ~WaypointController() = default;
  /// Drives from `from` toward `waypoint` in `problem`'s world, with `problem`'s robot, until
  /// the robot's centre is within `tolerance` of the waypoint, the next arc would collide
  /// (World::IsArcValid), or `max_steps` control steps. When `trace` is given, appends the
  /// driven poses, at most 1 world unit apart, the end pose last (not `from` itself).
  virtual HopResult Drive(const geometry::Problem& problem, const geometry::Pose2& from,
                          const geometry::Vec2& waypoint, double tolerance, long max_steps,
                          geometry::Path* trace) const = 0;
  /// Seconds of one control step.
  virtual double dt() const = 0;
  /// What it is, for a record's note ("ddpg controller from FILE, trained 41.2 s on ...").
  virtual std::string Describe() const = 0;
};

}  // namespace planbench::learners
