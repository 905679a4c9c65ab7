#include "geometry/shapes.h"

#include <algorithm>
#include <limits>

namespace planbench::geometry {
namespace {
double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
double SignedArea(const std::vector<Vec2>& v) {
  double area = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * area;
}
}  // namespace

bool IsStrictlyConvex(const std::vector<Vec2>& vertices) {
  const size_t n = vertices.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double c = Cross(vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
    if (c == 0.0) return false;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    const Vec2& d = vertices[(i + 2) % n];
    turning += std::atan2(c, (b.x - a.x) * (d.x - b.x) + (b.y - a.y) * (d.y - b.y));
  }
  // A star polygon turns the same way at every vertex but winds more than once.
  return std::abs(std::abs(turning) - 2.0 * kPi) < 1e-6;
}

std::vector<Vec2> CounterClockwise(std::vector<Vec2> vertices) {
  if (SignedArea(vertices) < 0.0) std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

}  // namespace planbench::geometry
