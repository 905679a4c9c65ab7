#pragma once
/// Closed-form planar distances between points, segments and convex polygons, shared by the
/// static world's swept-disc test and the moving obstacles' (geometry/world.cc,
/// geometry/world_moving.cc). Inline, so the static checks stay as fast as they were.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/pose.h"

namespace planbench::geometry::planar {

/// Distance from the point p to the segment ab (a point when a == b).
inline double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey);
}

/// Twice the signed area of the triangle oab (> 0: b lies to the left of o -> a).
inline double Orient(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Distance between segments pq and uv: zero when they cross, else attained at an end point.
inline double SegmentSegmentDistance(const Vec2& p, const Vec2& q, const Vec2& u, const Vec2& v) {
  const double d1 = Orient(p, q, u), d2 = Orient(p, q, v), d3 = Orient(u, v, p),
               d4 = Orient(u, v, q);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return 0.0;
  }
  return std::min({PointSegmentDistance(p, u, v), PointSegmentDistance(q, u, v),
                   PointSegmentDistance(u, p, q), PointSegmentDistance(v, p, q)});
}

/// Distance from the segment ab to a counter-clockwise convex polygon (0 when they meet).
inline double SegmentPolygonDistance(const Vec2& a, const Vec2& b, const std::vector<Vec2>& v) {
  bool a_inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& e0 = v[i];
    const Vec2& e1 = v[(i + 1) % v.size()];
    if (Orient(e0, e1, a) < 0.0) a_inside = false;
    best = std::min(best, SegmentSegmentDistance(a, b, e0, e1));
  }
  return a_inside ? 0.0 : best;
}

/// Signed distance from a point to a counter-clockwise convex polygon (negative inside).
inline double PolygonSignedDistance(const std::vector<Vec2>& v, const Vec2& p) {
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
    if (ex * (p.y - a.y) - ey * (p.x - a.x) < 0.0) inside = false;
  }
  return inside ? -best : best;
}

}  // namespace planbench::geometry::planar
