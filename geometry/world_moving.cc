// The World's queries in space and time: the robot disc against moving obstacles. FCL-free: every
// check is a closed-form distance (geometry/planar.h).
//
// Between two instants where a mover's velocity changes (MoverPath::Breakpoints) both the robot
// on a straight motion and the mover translate linearly, so the robot's centre relative to the
// mover moves along a segment: the swept disc is a capsule, and it is free exactly when that
// segment keeps a distance greater than the robot's radius from the mover's shape at t = 0. The
// check is exact over the interval; nothing is sampled. Arcs are split as IsArcValid splits them.

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/planar.h"
#include "geometry/world.h"

namespace planbench::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 Lerp(const Vec2& a, const Vec2& b, double f) {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

}  // namespace

void World::InitMovers() {
  mover_paths_.reserve(movers_.size());
  mover_outlines_.resize(movers_.size());
  for (size_t i = 0; i < movers_.size(); ++i) {
    mover_paths_.emplace_back(movers_[i], bounds_);
    const Obstacle& shape = movers_[i].shape;
    if (const auto* box = std::get_if<Box>(&shape)) {
      mover_outlines_[i] = {{box->x_min, box->y_min},
                            {box->x_max, box->y_min},
                            {box->x_max, box->y_max},
                            {box->x_min, box->y_max}};
    } else if (const auto* poly = std::get_if<Polygon>(&shape)) {
      mover_outlines_[i] = CounterClockwise(poly->vertices);
    }
  }
}

Vec2 World::MoverOffset(int i, double t) const { return mover_paths_[i].Offset(t); }

Vec2 World::MoverCentre(int i, double t) const {
  const Vec2 c = ShapeCentre(movers_[i].shape);
  const Vec2 d = MoverOffset(i, t);
  return {c.x + d.x, c.y + d.y};
}

Vec2 World::MoverVelocity(int i, double t, double h) const {
  if (!(h > 0.0)) return {0.0, 0.0};
  const double t1 = std::max(t, h), t0 = t1 - h;
  const Vec2 a = MoverOffset(i, t0), b = MoverOffset(i, t1);
  return {(b.x - a.x) / h, (b.y - a.y) / h};
}

Obstacle World::MoverShapeAt(int i, double t) const {
  return Translated(movers_[i].shape, MoverOffset(i, t));
}

double World::Separation(const Vec2& p, double t) const {
  double best = kInf;
  for (size_t i = 0; i < movers_.size(); ++i) {
    const Vec2 d = mover_paths_[i].Offset(t);
    const Vec2 q{p.x - d.x, p.y - d.y};  // the robot in the mover's frame at t = 0
    double dist;
    if (mover_outlines_[i].empty()) {
      const auto& c = std::get<Circle>(movers_[i].shape);
      dist = std::hypot(q.x - c.cx, q.y - c.cy) - c.r;
    } else {
      dist = planar::PolygonSignedDistance(mover_outlines_[i], q);
    }
    best = std::min(best, dist - robot_radius_);
  }
  return best;
}

int World::MoverHitAt(const Vec2& p, double t) const {
  for (size_t i = 0; i < movers_.size(); ++i) {
    if (!MoverClear(static_cast<int>(i), p, t, p, t, robot_radius_)) return static_cast<int>(i);
  }
  return -1;
}

bool World::IsValidAt(const Vec2& p, double t) const {
  if (!(t >= 0.0)) return false;
  return IsValid(p) && MoverHitAt(p, t) < 0;
}

bool World::MoverClear(int i, const Vec2& p1, double s1, const Vec2& p2, double s2,
                       double radius) const {
  const MoverPath& path = mover_paths_[i];
  const auto& outline = mover_outlines_[i];
  thread_local std::vector<double> times;
  times.assign(1, s1);
  path.Breakpoints(s1, s2, &times);
  times.push_back(s2);
  const double h = s2 - s1;
  Vec2 q_prev{0.0, 0.0};
  for (size_t k = 0; k < times.size(); ++k) {
    // The robot's centre relative to the mover (in the mover's frame at t = 0) at times[k].
    const Vec2 p = k == 0 ? p1 : k + 1 == times.size() ? p2 : Lerp(p1, p2, (times[k] - s1) / h);
    // A zero-length interval is one piece from p1 to p2 at s1 (the robot jumps).
    const Vec2 d = path.Offset(k + 1 == times.size() && h == 0.0 ? s1 : times[k]);
    const Vec2 q{p.x - d.x, p.y - d.y};
    if (k == 0) {
      q_prev = q;
      continue;
    }
    double dist;
    if (outline.empty()) {
      const auto& c = std::get<Circle>(movers_[i].shape);
      dist = planar::PointSegmentDistance({c.cx, c.cy}, q_prev, q) - c.r;
    } else {
      dist = planar::SegmentPolygonDistance(q_prev, q, outline);
    }
    if (!(dist > radius)) return false;  // touching is a collision
    q_prev = q;
  }
  return true;
}

bool World::MoversClear(const Vec2& p1, double s1, const Vec2& p2, double s2, double radius) const {
  for (size_t i = 0; i < movers_.size(); ++i) {
    if (!MoverClear(static_cast<int>(i), p1, s1, p2, s2, radius)) return false;
  }
  return true;
}

bool World::IsMotionValidAt(const Pose2& a, double t0, const Pose2& b, double t1) const {
  if (!(t0 >= 0.0) || !(t1 >= t0) || !std::isfinite(t1)) return false;
  if (!IsMotionValid(a, b)) return false;
  return MoversClear(a.position(), t0, b.position(), t1, robot_radius_);
}

// The earliest contact with each mover the motion touches, by bisection on the end time: a
// prefix [t0, t] of the motion collides from the contact time on, and each prefix is checked
// exactly, so the bracket holds the contact time.
World::MoverContact World::FirstMoverContact(const Pose2& a, double t0, const Pose2& b,
                                             double t1) const {
  MoverContact best;
  if (!(t0 >= 0.0) || !(t1 >= t0) || !std::isfinite(t1)) return best;
  const Vec2 pa = a.position(), pb = b.position();
  const double h = t1 - t0;
  auto at = [&](double t) { return h > 0.0 ? Lerp(pa, pb, (t - t0) / h) : pb; };
  for (size_t i = 0; i < movers_.size(); ++i) {
    const int m = static_cast<int>(i);
    if (MoverClear(m, pa, t0, pb, t1, robot_radius_)) continue;
    double lo = t0, hi = t1;
    if (!MoverClear(m, pa, t0, pa, t0, robot_radius_) || h == 0.0) {
      hi = t0;
    } else {
      while (hi - lo > 1e-9 * std::max(1.0, std::abs(hi))) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (MoverClear(m, pa, t0, at(mid), mid, robot_radius_) ? lo : hi) = mid;
      }
    }
    if (best.mover < 0 || hi < best.t) best = {m, hi};
  }
  return best;
}

// As IsArcValid: a piece of the arc over [s1, s2] is replaced by its chord driven at constant
// velocity over the same time. The robot's position on the arc is a curve with acceleration
// v |omega|, so it stays within e = v |omega| (s2 - s1)^2 / 8 of the chord's point at the same
// instant (the error bound of linear interpolation). The piece is free when the chord is free
// for radius r + e, collides when the chord collides for r - e, and is halved otherwise (e / 4).
bool World::IsArcValidAt(const Pose2& start, double t0, WheelSpeeds u, double dt,
                         const DiffDriveModel& model) const {
  if (!(t0 >= 0.0) || !(dt >= 0.0) || !std::isfinite(dt)) return false;
  if (!IsArcValid(start, u, dt, model)) return false;
  if (movers_.empty()) return true;
  const double speed = std::abs(DiffDriveModel::LinearSpeed(u));
  const double omega = std::abs(model.AngularSpeed(u));
  const Pose2 end = model.Propagate(start, u, dt);
  if (speed * dt == 0.0 || omega == 0.0) {
    return MoversClear(start.position(), t0, end.position(), t0 + dt, robot_radius_);
  }
  struct Piece {
    double s1, s2;
    Vec2 p1, p2;
  };
  std::vector<Piece> stack;
  const int pieces = std::max(1, static_cast<int>(std::ceil(omega * dt / (kPi / 2))));
  Vec2 prev = start.position();
  for (int k = 1; k <= pieces; ++k) {
    const double s = dt * k / pieces;
    const Vec2 next = k == pieces ? end.position() : model.Propagate(start, u, s).position();
    stack.push_back({dt * (k - 1) / pieces, s, prev, next});
    prev = next;
  }
  while (!stack.empty()) {
    const Piece s = stack.back();
    stack.pop_back();
    const double h = s.s2 - s.s1;
    const double e = speed * omega * h * h / 8.0;
    if (MoversClear(s.p1, t0 + s.s1, s.p2, t0 + s.s2, robot_radius_ + e)) continue;
    if (e < 1e-9) return false;  // grazing to within 1e-9: a collision, as IsArcValid says
    if (e < robot_radius_ && !MoversClear(s.p1, t0 + s.s1, s.p2, t0 + s.s2, robot_radius_ - e))
      return false;
    const double sm = 0.5 * (s.s1 + s.s2);
    const Vec2 m = model.Propagate(start, u, sm).position();
    stack.push_back({s.s1, sm, s.p1, m});
    stack.push_back({sm, s.s2, m, s.p2});
  }
  return true;
}

}  // namespace planbench::geometry
