#include "geometry/diff_drive.h"

#include <cmath>

namespace planbench::geometry {
namespace {
// sin(x)/x, with its Taylor series near 0 where the quotient loses precision.
double Sinc(double x) {
  if (std::abs(x) < 1e-4) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}
}  // namespace

// R (sin(theta + d) - sin theta) = v dt sinc(d/2) cos(theta + d/2), and
// -R (cos(theta + d) - cos theta) = v dt sinc(d/2) sin(theta + d/2), with d = omega dt and
// R = v / omega. The right-hand sides are the arc of Eq. 4-6 without the division by omega, so
// they cover the straight line (d = 0) and rotation in place (v = 0) exactly.
Pose2 DiffDriveModel::Propagate(const Pose2& start, WheelSpeeds u, double dt) const {
  const double v = LinearSpeed(u);
  const double d = AngularSpeed(u) * dt;
  const double chord = v * dt * Sinc(0.5 * d);
  const double mid = start.theta + 0.5 * d;
  return {start.x + chord * std::cos(mid), start.y + chord * std::sin(mid), start.theta + d};
}

WheelSpeeds DiffDriveModel::FromTwist(double v, double omega) const {
  return {v - 0.5 * omega * wheel_base_, v + 0.5 * omega * wheel_base_};
}

}  // namespace planbench::geometry
