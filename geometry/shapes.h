#pragma once
/// Obstacle shapes of a planar scene and the disc robot.

#include <variant>
#include <vector>

#include "geometry/pose.h"

namespace planbench::geometry {

/// Axis-aligned box [x_min, x_max] x [y_min, y_max].
struct Box {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
};

/// Disc obstacle with centre (cx, cy) and radius r.
struct Circle {
  double cx = 0.0, cy = 0.0, r = 0.0;
};

/// Convex polygon, vertices in either orientation (normalised to counter-clockwise on load).
struct Polygon {
  std::vector<Vec2> vertices;
};

/// One obstacle of a scene.
using Obstacle = std::variant<Box, Circle, Polygon>;

/// Axis-aligned world bounds; the robot disc must lie inside (touching allowed).
struct Bounds {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

/// The disc robot with differential drive.
struct Robot {
  double radius = 5.0;            ///< disc radius, world units
  double wheel_base = 8.0;        ///< wheel separation L, world units
  double max_wheel_speed = 10.0;  ///< |v_l|, |v_r| bound, world units per second
};

/// Whether the vertices form a strictly convex polygon (no three collinear, no self-crossing).
bool IsStrictlyConvex(const std::vector<Vec2>& vertices);

/// Returns the vertices in counter-clockwise order.
std::vector<Vec2> CounterClockwise(std::vector<Vec2> vertices);

}  // namespace planbench::geometry
