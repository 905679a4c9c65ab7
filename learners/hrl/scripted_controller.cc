#include "learners/hrl/scripted_controller.h"

#include <algorithm>
#include <cmath>

#include "geometry/diff_drive.h"
#include "geometry/world.h"

namespace planbench::learners {
namespace {

// Below this a turn or a distance is done: the arcs' closed form is exact to ~1e-15, so this
// only absorbs rounding.
constexpr double kEpsilon = 1e-9;

}  // namespace

HopResult ScriptedWaypointController::Drive(const geometry::Problem& problem,
                                            const geometry::Pose2& from,
                                            const geometry::Vec2& waypoint, double tolerance,
                                            long max_steps, geometry::Path* trace) const {
  const geometry::DiffDriveModel model(problem.robot.wheel_base);
  const geometry::World& world = *problem.world;
  const double v_max = problem.robot.max_wheel_speed;
  HopResult hop;
  hop.end = from;
  geometry::Pose2 pose = from;
  const double distance = geometry::Distance(from.position(), waypoint);
  if (distance <= tolerance) {
    hop.outcome = HopOutcome::kArrived;
    return hop;
  }
  auto account = [&](const geometry::Pose2& end, double length) {
    hop.length += length;
    hop.turning += std::abs(geometry::WrapAngle(end.theta - pose.theta));
    ++hop.steps;
    pose = end;
    hop.end = pose;
  };
  // Turn in place toward the waypoint at full wheel speed (omega = 2 v_max / L), the last step
  // at the rate that ends it, onto the exact bearing (the sum of the steps' angles would differ
  // from it by rounding, and a drive along a wall would then leave the bounds by 1e-15).
  const double omega_max = 2.0 * v_max / problem.robot.wheel_base;
  const double bearing = std::atan2(waypoint.y - pose.y, waypoint.x - pose.x);
  double turn = geometry::WrapAngle(bearing - pose.theta);
  while (std::abs(turn) > kEpsilon) {
    if (hop.steps >= max_steps) return hop;  // kTimeout
    const double omega = std::min(omega_max, std::abs(turn) / dt_) * (turn > 0 ? 1.0 : -1.0);
    // In place: IsArcValid checks the pose itself.
    if (!world.IsArcValid(pose, model.FromTwist(0.0, omega), dt_, model)) {
      hop.outcome = HopOutcome::kCollision;
      return hop;
    }
    turn -= omega * dt_;
    geometry::Pose2 end = pose;
    end.theta = std::abs(turn) > kEpsilon ? geometry::WrapAngle(pose.theta + omega * dt_) : bearing;
    if (trace) trace->push_back(end);
    account(end, 0.0);
  }
  // Drive straight at full speed, the last step at the speed that ends on the waypoint. The
  // points are taken on the segment itself (the arc's degenerate case, v_l = v_r) and each
  // step is checked by IsMotionValid, the same swept-disc test as IsArcValid's for a straight
  // arc: the closed form's rounding would otherwise put the end of a move along a wall, valid by
  // the contract (touching), 1e-15 outside the bounds.
  const geometry::Vec2 a = pose.position();
  const double total = geometry::Distance(a, waypoint);
  const double stride = v_max * dt_;
  double driven = 0.0;
  auto at = [&](double along) {
    const double f = along / total;
    return geometry::Pose2{a.x + f * (waypoint.x - a.x), a.y + f * (waypoint.y - a.y), bearing};
  };
  while (total - driven > kEpsilon) {
    if (hop.steps >= max_steps) return hop;  // kTimeout
    const bool last = total - driven <= stride;
    const double next = last ? total : driven + stride;
    const geometry::Pose2 end = last ? geometry::Pose2{waypoint.x, waypoint.y, bearing} : at(next);
    if (!world.IsMotionValid(pose, end)) {
      hop.outcome = HopOutcome::kCollision;
      return hop;
    }
    if (trace) {
      // Points at most 1 world unit apart along the step.
      const int pieces = std::max(1, static_cast<int>(std::ceil(next - driven - 1e-9)));
      for (int k = 1; k < pieces; ++k) trace->push_back(at(driven + (next - driven) * k / pieces));
      trace->push_back(end);
    }
    account(end, next - driven);
    driven = next;
  }
  hop.outcome = geometry::Distance(pose.position(), waypoint) <= tolerance ? HopOutcome::kArrived
                                                                           : HopOutcome::kTimeout;
  return hop;
}

std::string ScriptedWaypointController::Describe() const {
  return "scripted turn-then-drive controller (exact arcs, dt " + std::to_string(dt_) + " s)";
}

}  // namespace planbench::learners
