#pragma once
// Exact planar distances written independently of FCL: the reference the World is tested against.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <variant>

#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::testing {

using geometry::Box;
using geometry::Circle;
using geometry::Polygon;
using geometry::Vec2;

/// Distance from a point to a segment.
inline double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// Signed distance from a point to an obstacle (negative inside).
inline double SignedDistance(Vec2 p, const geometry::Obstacle& o) {
  if (const auto* b = std::get_if<Box>(&o)) {
    const double dx = std::max({b->x_min - p.x, 0.0, p.x - b->x_max});
    const double dy = std::max({b->y_min - p.y, 0.0, p.y - b->y_max});
    if (dx > 0 || dy > 0) return std::hypot(dx, dy);
    return -std::min({p.x - b->x_min, b->x_max - p.x, p.y - b->y_min, b->y_max - p.y});
  }
  if (const auto* c = std::get_if<Circle>(&o)) return std::hypot(p.x - c->cx, p.y - c->cy) - c->r;
  const auto v = geometry::CounterClockwise(std::get<Polygon>(o).vertices);
  bool inside = true;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    d = std::min(d, PointSegmentDistance(p, a, b));
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) inside = false;
  }
  return inside ? -d : d;
}

/// Signed clearance of a disc of radius r at p against a set of obstacles (obstacles only).
template <class Obstacles>
double ExactObstacleClearance(Vec2 p, double r, const Obstacles& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles) best = std::min(best, SignedDistance(p, o) - r);
  return best;
}

/// Validity by the contract: disc inside the bounds (touching allowed), farther than r from
/// every obstacle.
template <class Obstacles>
bool ExactIsValid(Vec2 p, double r, const geometry::Bounds& b, const Obstacles& obstacles) {
  if (p.x - r < b.x_min || p.x + r > b.x_max || p.y - r < b.y_min || p.y + r > b.y_max)
    return false;
  return ExactObstacleClearance(p, r, obstacles) > 0.0;
}

/// Exact check of a straight motion: the disc's sweep is free when the segment keeps a distance
/// greater than r from every obstacle. For boxes and polygons the segment-to-convex distance is
/// the minimum over the segment's ends against the shape and the shape's vertices against the
/// segment, unless they cross; circles use the point-segment distance of the centre.
template <class Obstacles>
bool ExactSegmentFree(Vec2 a, Vec2 b, double r, const geometry::Bounds& bounds,
                      const Obstacles& obstacles) {
  if (!ExactIsValid(a, r, bounds, obstacles) || !ExactIsValid(b, r, bounds, obstacles))
    return false;
  for (const auto& o : obstacles) {
    if (const auto* c = std::get_if<Circle>(&o)) {
      if (PointSegmentDistance({c->cx, c->cy}, a, b) <= c->r + r) return false;
      continue;
    }
    std::vector<Vec2> v;
    if (const auto* bx = std::get_if<Box>(&o)) {
      v = {{bx->x_min, bx->y_min},
           {bx->x_max, bx->y_min},
           {bx->x_max, bx->y_max},
           {bx->x_min, bx->y_max}};
    } else {
      v = geometry::CounterClockwise(std::get<Polygon>(o).vertices);
    }
    double d = std::min(SignedDistance(a, o), SignedDistance(b, o));
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec2 p = v[i], q = v[(i + 1) % v.size()];
      d = std::min(d, PointSegmentDistance(p, a, b));
      // Proper crossing of the motion segment with an edge means distance 0.
      auto cross = [](Vec2 o1, Vec2 o2, Vec2 o3) {
        return (o2.x - o1.x) * (o3.y - o1.y) - (o2.y - o1.y) * (o3.x - o1.x);
      };
      const double d1 = cross(a, b, p), d2 = cross(a, b, q), d3 = cross(p, q, a),
                   d4 = cross(p, q, b);
      if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) d = 0.0;
    }
    if (d <= r) return false;
  }
  return true;
}

/// Where the ray o + t (cos a, sin a), t >= 0, first meets the segment pq, or +infinity: the
/// ray and the segment as two parametric lines solved by Cramer's rule (collinear overlaps
/// count from their nearest end).
inline double RaySegmentHit(Vec2 o, double a, Vec2 p, Vec2 q) {
  const double dx = std::cos(a), dy = std::sin(a);
  const double ex = q.x - p.x, ey = q.y - p.y;
  const double det = ex * dy - dx * ey;  // det of [d, -e]
  const double wx = p.x - o.x, wy = p.y - o.y;
  if (det == 0.0) {
    if (wx * dy - wy * dx != 0.0) return std::numeric_limits<double>::infinity();
    // Collinear: the nearest end ahead, if any.
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2 e : {p, q}) {
      const double t = (e.x - o.x) * dx + (e.y - o.y) * dy;
      if (t >= 0.0) best = std::min(best, t);
    }
    return best;
  }
  const double t = (ex * wy - ey * wx) / det;  // along the ray
  const double s = (dx * wy - dy * wx) / det;  // along the segment
  if (t < 0.0 || s < -1e-12 || s > 1.0 + 1e-12) return std::numeric_limits<double>::infinity();
  return t;
}

/// Ray cast by the contract of World::RayCast, written independently: 0 from inside or on an
/// obstacle or outside the bounds, else the nearest crossing of any obstacle edge, circle or
/// bounds edge along the ray, capped at max_range.
template <class Obstacles>
double ExactRayCast(Vec2 o, double a, double max_range, const geometry::Bounds& b,
                    const Obstacles& obstacles) {
  if (!(o.x > b.x_min && o.x < b.x_max && o.y > b.y_min && o.y < b.y_max)) return 0.0;
  double t = max_range;
  const Vec2 corners[4] = {
      {b.x_min, b.y_min}, {b.x_max, b.y_min}, {b.x_max, b.y_max}, {b.x_min, b.y_max}};
  for (int i = 0; i < 4; ++i)
    t = std::min(t, RaySegmentHit(o, a, corners[i], corners[(i + 1) % 4]));
  for (const auto& obstacle : obstacles) {
    if (SignedDistance(o, obstacle) <= 0.0) return 0.0;
    if (const auto* c = std::get_if<Circle>(&obstacle)) {
      const double dx = std::cos(a), dy = std::sin(a);
      const double px = o.x - c->cx, py = o.y - c->cy;
      const double bb = px * dx + py * dy, cc = px * px + py * py - c->r * c->r;
      const double disc = bb * bb - cc;
      if (disc >= 0.0) {
        const double root = -bb - std::sqrt(disc);
        if (root >= 0.0) t = std::min(t, root);
      }
      continue;
    }
    std::vector<Vec2> v;
    if (const auto* bx = std::get_if<Box>(&obstacle)) {
      v = {{bx->x_min, bx->y_min},
           {bx->x_max, bx->y_min},
           {bx->x_max, bx->y_max},
           {bx->x_min, bx->y_max}};
    } else {
      v = std::get<Polygon>(obstacle).vertices;
    }
    for (size_t i = 0; i < v.size(); ++i)
      t = std::min(t, RaySegmentHit(o, a, v[i], v[(i + 1) % v.size()]));
  }
  return t;
}

/// Exact check of one piece of a driven trajectory: the circular arc (or straight segment) that
/// leaves pose `a` along its heading (forwards or backwards) and passes through `b`, the shape
/// of a differential-drive motion at constant wheel speeds. Obstacles: the arc is cut into
/// pieces whose sagitta s is below 1e-7; each piece is free when its chord keeps a distance
/// greater than r + s from every obstacle (the arc lies within s of its chord), conservative by
/// 1e-7. Bounds: the disc at the arc's ends and at its extreme points (where the heading is a
/// multiple of pi/2) lies inside them, exactly (touching allowed, as the start does).
template <class Obstacles>
bool ExactArcFree(const geometry::Pose2& a, Vec2 b, double r, const geometry::Bounds& bounds,
                  const Obstacles& obstacles) {
  const double inf = std::numeric_limits<double>::infinity();
  const geometry::Bounds open{-inf, -inf, inf, inf};
  auto inside = [&](Vec2 p) {
    return p.x - r >= bounds.x_min && p.x + r <= bounds.x_max && p.y - r >= bounds.y_min &&
           p.y + r <= bounds.y_max;
  };
  if (!inside(a.position()) || !inside(b)) return false;
  const double cx = b.x - a.x, cy = b.y - a.y;
  const double chord = std::hypot(cx, cy);
  if (chord == 0.0) return ExactIsValid(b, r, bounds, obstacles);
  double tx = std::cos(a.theta), ty = std::sin(a.theta);
  if (tx * cx + ty * cy < 0.0) {  // driving backwards: the same arc with the heading reversed
    tx = -tx;
    ty = -ty;
  }
  // The heading turns by twice the angle between the tangent and the chord.
  const double turn = 2.0 * std::atan2(tx * cy - ty * cx, tx * cx + ty * cy);
  if (std::abs(turn) < 1e-12) return ExactSegmentFree(a.position(), b, r, bounds, obstacles);
  const double radius = chord / (2.0 * std::sin(turn / 2.0));  // signed, as v / omega
  const double th = std::atan2(ty, tx);
  auto at = [&](double f) {
    const double t = th + f * turn;
    return Vec2{a.x + radius * (std::sin(t) - std::sin(th)),
                a.y - radius * (std::cos(t) - std::cos(th))};
  };
  const double lo = std::min(th, th + turn), hi = std::max(th, th + turn);
  for (double k = std::ceil(lo / (geometry::kPi / 2)); k * (geometry::kPi / 2) <= hi; k += 1.0) {
    if (!inside(at((k * (geometry::kPi / 2) - th) / turn))) return false;
  }
  int pieces = 1;
  auto sagitta = [&](int m) { return std::abs(radius) * (1.0 - std::cos(turn / (2.0 * m))); };
  while (sagitta(pieces) > 1e-7) pieces *= 2;
  const double s = sagitta(pieces);
  Vec2 prev = a.position();
  for (int k = 1; k <= pieces; ++k) {
    const Vec2 next = k == pieces ? b : at(static_cast<double>(k) / pieces);
    if (!ExactSegmentFree(prev, next, r + s, open, obstacles)) return false;
    prev = next;
  }
  return true;
}

/// Every piece of a driven trajectory passes ExactArcFree and consecutive points are at most
/// `spacing` apart (CONTRACTS.md: a continuous learner's path). Returns "" or what fails.
template <class Obstacles>
std::string ExactTrajectoryCheck(const geometry::Path& path, double r,
                                 const geometry::Bounds& bounds, const Obstacles& obstacles,
                                 double spacing = 1.0) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = geometry::Distance(path[i], path[i + 1]);
    if (d > spacing + 1e-9) {
      return "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " are " +
             std::to_string(d) + " apart";
    }
    if (!ExactArcFree(path[i], path[i + 1].position(), r, bounds, obstacles)) {
      return "the arc from point " + std::to_string(i) + " collides";
    }
    if (!ExactSegmentFree(path[i].position(), path[i + 1].position(), r, bounds, obstacles)) {
      return "the segment from point " + std::to_string(i) + " collides";
    }
  }
  return "";
}

}  // namespace planbench::testing
