#pragma once
/// Planar poses and paths, the units every layer speaks (world units, radians).

#include <cmath>
#include <vector>

namespace planbench::geometry {

/// A point in the plane, world units.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// A planar pose: position in world units and heading in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
};

/// A path is a sequence of poses; consecutive poses are joined by straight segments.
using Path = std::vector<Pose2>;

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into [-pi, pi).
inline double WrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

/// Euclidean distance between two points.
inline double Distance(const Vec2& a, const Vec2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Euclidean distance between the positions of two poses (heading ignored).
inline double Distance(const Pose2& a, const Pose2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Sets each pose's heading to the direction of the segment that leaves it (the last pose keeps
/// the heading of the segment that arrives). Zero-length segments inherit the previous heading.
void AssignSegmentHeadings(Path& path);

}  // namespace planbench::geometry
