#pragma once
/// Differential-drive kinematics (PAPER.md Eq. 1-6 with the paper's slips corrected).

#include "geometry/pose.h"

namespace planbench::geometry {

/// Wheel speeds of a two-wheel differential-drive robot (world units per second).
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// Exact kinematic model of a differential-drive robot with wheel separation L.
///   v = (v_l + v_r) / 2,  omega = (v_r - v_l) / L,  R = v / omega,
/// over dt the centre follows an arc with dtheta = omega dt:
///   x' = x + R (sin(theta + dtheta) - sin theta),  y' = y - R (cos(theta + dtheta) - cos theta).
/// When v_l = v_r the arc degenerates to a straight line; the closed form below uses
/// sin(d/2)/(d/2) so that both cases share one expression with no division by zero.
class DiffDriveModel {
 public:
  explicit DiffDriveModel(double wheel_base) : wheel_base_(wheel_base) {}

  /// Pose after applying constant wheel speeds for dt seconds from `start`.
  Pose2 Propagate(const Pose2& start, WheelSpeeds u, double dt) const;

  /// Linear speed v of the centre.
  static double LinearSpeed(WheelSpeeds u) { return 0.5 * (u.left + u.right); }
  /// Angular speed omega (counter-clockwise positive).
  double AngularSpeed(WheelSpeeds u) const { return (u.right - u.left) / wheel_base_; }
  /// Wheel speeds that realise linear speed v and angular speed omega.
  WheelSpeeds FromTwist(double v, double omega) const;

  double wheel_base() const { return wheel_base_; }

 private:
  double wheel_base_;
};

}  // namespace planbench::geometry
