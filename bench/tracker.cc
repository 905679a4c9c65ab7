#include "bench/tracker.h"

#include <algorithm>
#include <cmath>

namespace planbench::bench {
namespace {

double Wrap(double a) { return std::remainder(a, 2.0 * geometry::kPi); }

}  // namespace

PurePursuit::PurePursuit(const geometry::Robot& robot, double control_dt, double lookahead,
                         double rotate_above_rad, double reached)
    : robot_(robot),
      model_(robot.wheel_base),
      dt_(control_dt),
      lookahead_(lookahead),
      rotate_above_(rotate_above_rad),
      reached_(reached) {}

void PurePursuit::SetPath(geometry::Path path) {
  path_ = std::move(path);
  next_ = path_.size() > 1 ? 1 : path_.size();
}

geometry::WheelSpeeds PurePursuit::Track(const geometry::Pose2& pose) {
  if (path_.empty()) return {0.0, 0.0};
  const geometry::Vec2 p = pose.position();
  // Advance past the vertices reached or overtaken (the projection beyond the segment's end).
  while (next_ < path_.size()) {
    const geometry::Vec2 a = path_[next_ - (next_ > 0 ? 1 : 0)].position();
    const geometry::Vec2 b = path_[next_].position();
    const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    const double s = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 1.0;
    if (std::hypot(b.x - p.x, b.y - p.y) > reached_ && s < 1.0) break;
    ++next_;
  }
  if (next_ >= path_.size()) {
    // Past the last vertex: close on it (the goal region is around it).
    next_ = path_.size();
  }
  const size_t end = std::min(next_, path_.size() - 1);
  const geometry::Vec2 b = path_[end].position();
  geometry::Vec2 target = b;
  if (next_ > 0 && next_ < path_.size()) {
    const geometry::Vec2 a = path_[next_ - 1].position();
    const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    if (len > 0.0) {
      const double s = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len, 0.0, len);
      const double ahead = std::min(len, s + lookahead_);
      target = {a.x + ex * ahead / len, a.y + ey * ahead / len};
    }
  }
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const double dx = target.x - p.x, dy = target.y - p.y;
  const double lx = c * dx + sn * dy, ly = -sn * dx + c * dy;  // in the robot's frame
  const double dist = std::hypot(lx, ly);
  const double vmax = robot_.max_wheel_speed;
  const double omega_max = 2.0 * vmax / robot_.wheel_base;
  if (dist < 1e-9) return {0.0, 0.0};
  const double alpha = std::atan2(ly, lx);
  if (std::abs(alpha) > rotate_above_) {
    const double omega = std::clamp(Wrap(alpha) / dt_, -omega_max, omega_max);
    return model_.FromTwist(0.0, omega);
  }
  const double to_vertex = std::hypot(b.x - p.x, b.y - p.y);
  const double v = std::min(vmax, std::max(to_vertex, 0.05) / dt_);
  const double kappa = 2.0 * ly / (dist * dist);
  geometry::WheelSpeeds u = model_.FromTwist(v, v * kappa);
  const double top = std::max(std::abs(u.left), std::abs(u.right));
  if (top > vmax) u = {u.left * vmax / top, u.right * vmax / top};  // same arc, slower
  return u;
}

}  // namespace planbench::bench
