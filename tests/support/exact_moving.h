#pragma once
// An independent reference for the World's checks against moving obstacles, written without FCL
// and without geometry/moving.cc or geometry/planar.h. A mover's motion is simulated event by
// event (wall hits, waypoint arrivals) rather than folded in closed form, and a motion collides
// when the set of instants at which the robot's centre lies in the mover's shape grown by the
// robot's radius is non-empty: that set is a union of intervals found by clipping (linear
// constraints for the shape's interior and the strips along its edges, quadratics for the discs
// at its vertices or the whole disc of a circle), not a minimum distance.

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "geometry/moving.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::testing {

/// A mover's displacement as knots (t, offset) from t = 0 to t_end, linear between knots.
struct OracleTrack {
  std::vector<double> t;
  std::vector<geometry::Vec2> offset;

  geometry::Vec2 At(double s) const {
    if (s <= t.front()) return offset.front();
    if (s >= t.back()) return offset.back();
    const size_t k = std::upper_bound(t.begin(), t.end(), s) - t.begin();
    const double f = t[k] > t[k - 1] ? (s - t[k - 1]) / (t[k] - t[k - 1]) : 0.0;
    return {offset[k - 1].x + f * (offset[k].x - offset[k - 1].x),
            offset[k - 1].y + f * (offset[k].y - offset[k - 1].y)};
  }
};

namespace oracle_detail {

inline geometry::Vec2 Centre(const geometry::Obstacle& o) {
  if (const auto* b = std::get_if<geometry::Box>(&o))
    return {(b->x_min + b->x_max) / 2, (b->y_min + b->y_max) / 2};
  if (const auto* c = std::get_if<geometry::Circle>(&o)) return {c->cx, c->cy};
  const auto& v = std::get<geometry::Polygon>(o).vertices;
  double x = 0, y = 0;
  for (const auto& p : v) x += p.x, y += p.y;
  return {x / v.size(), y / v.size()};
}

// The shape's reach from its centre: left, bottom, right, top.
inline void Reach(const geometry::Obstacle& o, double r[4]) {
  const auto c = Centre(o);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  if (const auto* b = std::get_if<geometry::Box>(&o)) {
    x0 = b->x_min, y0 = b->y_min, x1 = b->x_max, y1 = b->y_max;
  } else if (const auto* d = std::get_if<geometry::Circle>(&o)) {
    x0 = d->cx - d->r, y0 = d->cy - d->r, x1 = d->cx + d->r, y1 = d->cy + d->r;
  } else {
    for (const auto& p : std::get<geometry::Polygon>(o).vertices) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
  }
  r[0] = c.x - x0, r[1] = c.y - y0, r[2] = x1 - c.x, r[3] = y1 - c.y;
}

inline void Bouncing(const geometry::MovingObstacle& m, const geometry::Bounds& b, double t_end,
                     OracleTrack* track) {
  double reach[4];
  Reach(m.shape, reach);
  const auto c0 = Centre(m.shape);
  const double lo[2] = {b.x_min + reach[0], b.y_min + reach[1]};
  const double hi[2] = {b.x_max - reach[2], b.y_max - reach[3]};
  double x[2] = {c0.x, c0.y}, v[2] = {m.velocity.x, m.velocity.y}, t = 0.0;
  for (int guard = 0; guard < 1000000; ++guard) {
    double hit[2];
    for (int k = 0; k < 2; ++k) {
      hit[k] = v[k] > 0   ? (hi[k] - x[k]) / v[k]
               : v[k] < 0 ? (lo[k] - x[k]) / v[k]
                          : std::numeric_limits<double>::infinity();
    }
    const double step = std::min(hit[0], hit[1]);
    if (t + step >= t_end) break;
    for (int k = 0; k < 2; ++k) x[k] += v[k] * step;
    t += step;
    for (int k = 0; k < 2; ++k) {
      if (hit[k] == step) x[k] = v[k] > 0 ? hi[k] : lo[k], v[k] = -v[k];
    }
    track->t.push_back(t);
    track->offset.push_back({x[0] - c0.x, x[1] - c0.y});
  }
  const double rest = t_end - t;
  track->t.push_back(t_end);
  track->offset.push_back({x[0] + v[0] * rest - c0.x, x[1] + v[1] * rest - c0.y});
}

inline void AlongWaypoints(const geometry::MovingObstacle& m, double t_end, OracleTrack* track) {
  const auto& w = m.waypoints;
  const int n = static_cast<int>(w.size());
  const auto c0 = w[0];
  int at = 0, dir = 1;
  double t = 0.0;
  while (t < t_end) {
    int next = at + dir;
    if (m.mode == geometry::MoverMode::kOnce && next >= n) break;
    if (m.mode == geometry::MoverMode::kLoop && next >= n) next = 0;
    if (m.mode == geometry::MoverMode::kYoyo && (next >= n || next < 0)) {
      dir = -dir;
      next = at + dir;
    }
    const double len = std::hypot(w[next].x - w[at].x, w[next].y - w[at].y);
    at = next;
    if (len == 0.0) continue;  // a loop whose last waypoint is its first
    t += len / m.speed;
    track->t.push_back(std::min(t, t_end));
    if (t <= t_end) {
      track->offset.push_back({w[at].x - c0.x, w[at].y - c0.y});
    } else {  // cut at t_end, part way to `at`
      const int from = m.mode == geometry::MoverMode::kLoop && at == 0 ? n - 1 : at - dir;
      const double f = 1.0 - (t - t_end) * m.speed / len;
      const auto& a = w[from];
      track->offset.push_back({a.x + f * (w[at].x - a.x) - c0.x, a.y + f * (w[at].y - a.y) - c0.y});
    }
  }
  if (track->t.back() < t_end) {
    track->t.push_back(t_end);
    track->offset.push_back(track->offset.back());
  }
}

// [lo, hi] of tau in which alpha + beta tau lies in [a, b]; intersected into *lo, *hi.
inline void ClipLinear(double alpha, double beta, double a, double b, double* lo, double* hi) {
  if (beta == 0.0) {
    if (alpha < a || alpha > b) *lo = 1, *hi = 0;
    return;
  }
  double t1 = (a - alpha) / beta, t2 = (b - alpha) / beta;
  if (t1 > t2) std::swap(t1, t2);
  *lo = std::max(*lo, t1);
  *hi = std::min(*hi, t2);
}

// Some tau in [0, 1] has |q(tau) - c| <= r, q(tau) = q + tau d.
inline bool HitsDisc(geometry::Vec2 q, geometry::Vec2 d, geometry::Vec2 c, double r) {
  const double px = q.x - c.x, py = q.y - c.y;
  const double A = d.x * d.x + d.y * d.y, B = 2 * (px * d.x + py * d.y),
               C = px * px + py * py - r * r;
  if (C <= 0) return true;
  if (A == 0) return false;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  const double t1 = (-B - s) / (2 * A), t2 = (-B + s) / (2 * A);
  return t1 <= 1.0 && t2 >= 0.0;
}

inline bool HitsRect(geometry::Vec2 q, geometry::Vec2 d, double x0, double y0, double x1,
                     double y1) {
  double lo = 0, hi = 1;
  ClipLinear(q.x, d.x, x0, x1, &lo, &hi);
  ClipLinear(q.y, d.y, y0, y1, &lo, &hi);
  return lo <= hi;
}

}  // namespace oracle_detail

/// The mover's track from t = 0 to t_end (`bounds`: what a bouncing mover reflects off).
inline OracleTrack SimulateMover(const geometry::MovingObstacle& m, const geometry::Bounds& bounds,
                                 double t_end) {
  OracleTrack track;
  track.t.push_back(0.0);
  track.offset.push_back({0.0, 0.0});
  if (m.has_waypoints) {
    oracle_detail::AlongWaypoints(m, t_end, &track);
  } else if (m.bounce) {
    oracle_detail::Bouncing(m, bounds, t_end, &track);
  } else {
    track.t.push_back(t_end);
    track.offset.push_back({m.velocity.x * t_end, m.velocity.y * t_end});
  }
  return track;
}

/// The point moving from q to q + d over tau in [0, 1] comes within r of the shape (touching
/// counts).
inline bool OracleSegmentHitsShape(geometry::Vec2 q, geometry::Vec2 d,
                                   const geometry::Obstacle& shape, double r) {
  using namespace oracle_detail;
  if (const auto* c = std::get_if<geometry::Circle>(&shape))
    return HitsDisc(q, d, {c->cx, c->cy}, c->r + r);
  if (const auto* b = std::get_if<geometry::Box>(&shape)) {
    return HitsRect(q, d, b->x_min - r, b->y_min, b->x_max + r, b->y_max) ||
           HitsRect(q, d, b->x_min, b->y_min - r, b->x_max, b->y_max + r) ||
           HitsDisc(q, d, {b->x_min, b->y_min}, r) || HitsDisc(q, d, {b->x_max, b->y_min}, r) ||
           HitsDisc(q, d, {b->x_min, b->y_max}, r) || HitsDisc(q, d, {b->x_max, b->y_max}, r);
  }
  auto v = std::get<geometry::Polygon>(shape).vertices;
  double area = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& e = v[(i + 1) % v.size()];
    area += a.x * e.y - e.x * a.y;
  }
  if (area < 0) std::reverse(v.begin(), v.end());
  double lo = 0, hi = 1;  // the interior: to the left of every edge
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& e = v[(i + 1) % v.size()];
    const double nx = -(e.y - a.y), ny = e.x - a.x;  // inward normal
    ClipLinear(nx * (q.x - a.x) + ny * (q.y - a.y), nx * d.x + ny * d.y, 0.0,
               std::numeric_limits<double>::infinity(), &lo, &hi);
  }
  if (lo <= hi) return true;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& e = v[(i + 1) % v.size()];
    if (HitsDisc(q, d, a, r)) return true;
    const double ex = e.x - a.x, ey = e.y - a.y, len = std::hypot(ex, ey);
    double s0 = 0, s1 = 1;  // the strip beside the edge: along it in [0, len], across |.| <= r
    ClipLinear(((q.x - a.x) * ex + (q.y - a.y) * ey) / len, (d.x * ex + d.y * ey) / len, 0.0, len,
               &s0, &s1);
    ClipLinear(((q.y - a.y) * ex - (q.x - a.x) * ey) / len, (d.y * ex - d.x * ey) / len, -r, r, &s0,
               &s1);
    if (s0 <= s1) return true;
  }
  return false;
}

/// The robot (radius r) moving linearly from a at t0 to b at t1 touches the mover.
inline bool OracleMotionHitsMover(const OracleTrack& track, const geometry::Obstacle& shape,
                                  geometry::Vec2 a, double t0, geometry::Vec2 b, double t1,
                                  double r) {
  std::vector<double> times{t0};
  for (double t : track.t)
    if (t > t0 && t < t1) times.push_back(t);
  times.push_back(t1);
  auto robot = [&](double t) {
    const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    return geometry::Vec2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
  };
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    const auto p = k == 0 ? a : robot(times[k]);
    const auto p2 = k + 2 == times.size() ? b : robot(times[k + 1]);
    const auto o = track.At(times[k]), o2 = track.At(times[k + 1]);
    const geometry::Vec2 q{p.x - o.x, p.y - o.y};
    const geometry::Vec2 d{p2.x - o2.x - q.x, p2.y - o2.y - q.y};
    if (OracleSegmentHitsShape(q, d, shape, r)) return true;
  }
  return false;
}

}  // namespace planbench::testing
