#pragma once
/// Moving obstacles (CONTRACTS.md, "Moving obstacles"): a shape whose pose at t = 0 is as the
/// scene gives it, translated over time at a constant velocity (reflecting off the bounds) or
/// with its centre along waypoints at a speed. Every position is closed form, so the World can
/// check motions exactly over intervals (geometry/world.h).

#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::geometry {

/// What a mover following waypoints does at the last one.
enum class MoverMode {
  kLoop,  ///< goes on straight to the first waypoint and around again
  kYoyo,  ///< goes back through the waypoints in reverse, and forth again
  kOnce,  ///< stops there
};

/// The mode's name in a scene file: loop, yoyo, once.
const char* MoverModeName(MoverMode mode);

/// One moving obstacle of a scene.
struct MovingObstacle {
  Obstacle shape;               ///< its pose at t = 0 (a polygon's vertices counter-clockwise)
  bool has_waypoints = false;   ///< false: constant `velocity`; true: `waypoints` at `speed`
  Vec2 velocity{0.0, 0.0};      ///< world units per second
  bool bounce = true;           ///< a component changes sign where the shape's edge meets a bound
  std::vector<Vec2> waypoints;  ///< the centre's path; the first is ShapeCentre(shape)
  double speed = 0.0;           ///< along the waypoints, world units per second, > 0
  MoverMode mode = MoverMode::kLoop;
};

/// The point a mover's waypoints refer to: a box's or circle's centre, a polygon's vertex mean.
Vec2 ShapeCentre(const Obstacle& shape);
/// The shape moved by `d`.
Obstacle Translated(const Obstacle& shape, const Vec2& d);
/// The shape's bounding box.
Bounds ShapeExtent(const Obstacle& shape);
/// "circle r 4", "box 10 x 20", "polygon of 5 vertices": the shape's kind and size, for reports.
std::string DescribeShape(const Obstacle& shape);
/// "velocity (1, 0) bouncing", "waypoints x3 at speed 6, yoyo": a mover's motion, for reports.
std::string DescribeMotion(const MovingObstacle& mover);

/// The most velocity changes a second a scene's mover may make (reflections, waypoints passed):
/// beyond it a check over a second would split into more pieces than any robot needs, and a
/// shape that nearly fills the bounds at a high speed would make a check of a short motion hang.
constexpr double kMaxMoverBreakpointRate = 1000.0;

/// A mover's motion in closed form: the shape's displacement at any time and the instants where
/// its velocity changes (reflections off the bounds, waypoint arrivals). Between two consecutive
/// such instants the displacement is linear in time.
class MoverPath {
 public:
  /// `bounds` is what a bouncing mover reflects off; it must hold the shape at t = 0.
  MoverPath(const MovingObstacle& mover, const Bounds& bounds);

  /// The shape's displacement from its pose at t = 0, at time t >= 0.
  Vec2 Offset(double t) const;
  /// Appends the instants in the open interval (t0, t1) where the velocity changes, ascending.
  void Breakpoints(double t0, double t1, std::vector<double>* out) const;
  /// How many times a second the velocity changes, at most (0 for a mover that changes it a
  /// bounded number of times): a check over an interval splits it into about this many pieces
  /// a second, so scenes bound it (kMaxMoverBreakpointRate).
  double BreakpointRate() const;

 private:
  Vec2 OffsetAlongWaypoints(double t) const;
  double FoldAxis(int axis, double t) const;

  bool waypoints_ = false;
  bool bounce_ = true;
  // Constant velocity: per axis, the centre's range [lo_, lo_ + span_] and its start in it.
  double v_[2] = {0.0, 0.0}, lo_[2] = {0.0, 0.0}, span_[2] = {0.0, 0.0}, u0_[2] = {0.0, 0.0};
  Vec2 centre_{0.0, 0.0};
  // Waypoints: one period's polyline (loop: back to the first; yoyo: back the same way) and the
  // arc length at each of its points.
  std::vector<Vec2> points_;
  std::vector<double> arc_;
  double speed_ = 0.0;
  bool periodic_ = true;
};

}  // namespace planbench::geometry
