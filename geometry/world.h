#pragma once
/// The collision world: a disc robot against boxes, circles and convex polygons, built on FCL,
/// and against moving obstacles (geometry/moving.h) in space and time.
/// This header is FCL-free; geometry/world.cc is the only code in planbench that includes FCL.

#include <memory>
#include <vector>

#include "geometry/diff_drive.h"
#include "geometry/moving.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::geometry {

/// Const, thread-safe collision queries for one disc robot in a planar world.
/// Obstacles live in FCL's dynamic AABB tree broadphase, so worlds of thousands of boxes (grid
/// maps) answer a validity query by visiting only the few leaves near the robot. The queries
/// without a time see the static obstacles only; the `...At` queries add the moving ones.
class World {
 public:
  World(Bounds bounds, double robot_radius, std::vector<Obstacle> obstacles,
        std::vector<MovingObstacle> movers = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The robot disc at `p` lies inside the bounds (touching allowed) and is farther than its
  /// radius from every obstacle (touching an obstacle is a collision).
  bool IsValid(const Vec2& p) const;
  bool IsValid(const Pose2& p) const { return IsValid(p.position()); }

  /// Signed clearance of the robot disc at `p`: the distance from the disc to the nearest
  /// obstacle (negative inside one, by the penetration depth) or to the bounds, whichever is
  /// smaller. A pose with clearance > 0 is valid; the converse holds up to touching the bounds.
  double Clearance(const Vec2& p) const;
  double Clearance(const Pose2& p) const { return Clearance(p.position()); }
  /// Clearance to obstacles only (ignores the bounds); +infinity in an empty world.
  double ObstacleClearance(const Vec2& p) const;

  /// The disc swept along the straight segment a -> b never collides (both ends included).
  bool IsMotionValid(const Pose2& a, const Pose2& b) const;

  /// The disc swept along the arc of the differential-drive model from `start` with wheel
  /// speeds `u` for `dt` seconds never collides. In-place rotations only check `start`.
  bool IsArcValid(const Pose2& start, WheelSpeeds u, double dt, const DiffDriveModel& model) const;

  /// Range sensing: the distance from `origin` along the ray at absolute angle `angle` (rad) to
  /// the first point of an obstacle or of the bounds' edge, or `max_range` when nothing is
  /// nearer. Measured from `origin` (a robot's centre), not from the disc's edge; 0 when the
  /// origin lies inside an obstacle (its boundary included) or outside the bounds. Exact, in
  /// closed form: slabs for boxes, a quadratic for circles, Cyrus-Beck clipping for convex
  /// polygons; FCL's broadphase only culls.
  double RayCast(const Vec2& origin, double angle, double max_range) const;
  /// `n` rays from `origin` at the absolute angles `angles`, written to `ranges`: as n calls of
  /// RayCast (bit for bit), with one broadphase query for the whole fan.
  void RayFan(const Vec2& origin, const double* angles, int n, double max_range,
              double* ranges) const;

  // --- Moving obstacles (geometry/world_moving.cc). Times are seconds from t = 0, when the robot
  // leaves the start; a time that is negative or NaN is never valid.

  bool HasMovers() const { return !movers_.empty(); }
  const std::vector<MovingObstacle>& movers() const { return movers_; }
  /// Mover i's displacement from its pose at t = 0, and its centre, at time t.
  Vec2 MoverOffset(int i, double t) const;
  Vec2 MoverCentre(int i, double t) const;
  /// Mover i's velocity as measured over the last `h` seconds before t (over [0, h] when t < h):
  /// what a robot tracking the mover sees, without its future turns. World units per second.
  Vec2 MoverVelocity(int i, double t, double h) const;
  /// Mover i's shape at time t.
  Obstacle MoverShapeAt(int i, double t) const;

  /// Valid against the static world and farther than the robot's radius from every mover at t.
  bool IsValidAt(const Vec2& p, double t) const;
  bool IsValidAt(const Pose2& p, double t) const { return IsValidAt(p.position(), t); }
  /// The first mover (by index) that the robot disc at p touches at t, or -1.
  int MoverHitAt(const Vec2& p, double t) const;
  /// Least signed distance from the robot disc at p to any mover at t (negative when they
  /// overlap: minus the depth of the robot's centre inside the mover grown by the radius);
  /// +infinity without movers.
  double Separation(const Vec2& p, double t) const;

  /// The robot moving at constant velocity from a at t0 to b at t1 (t0 <= t1) never collides:
  /// IsMotionValid(a, b) against the static world, and exactly over [t0, t1] against the movers.
  bool IsMotionValidAt(const Pose2& a, double t0, const Pose2& b, double t1) const;
  /// Where a motion first touches a mover: its index (-1: never) and the time, to within 1e-9 s.
  struct MoverContact {
    int mover = -1;
    double t = 0.0;
  };
  MoverContact FirstMoverContact(const Pose2& a, double t0, const Pose2& b, double t1) const;
  /// IsArcValid, and the arc driven from t0 to t0 + dt never touches a mover.
  bool IsArcValidAt(const Pose2& start, double t0, WheelSpeeds u, double dt,
                    const DiffDriveModel& model) const;

  const Bounds& bounds() const { return bounds_; }
  double robot_radius() const { return robot_radius_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

 private:
  double BoundsClearance(const Vec2& p) const;
  /// IsValid without counting a check (geometry/check_count.h): the end poses that a motion
  /// check tests inside it.
  bool Free(const Vec2& p) const;
  /// The segment ab keeps a distance greater than `radius` from every obstacle.
  bool SegmentClear(const Vec2& a, const Vec2& b, double radius) const;

  /// Over [s1, s2] the robot moves linearly from p1 to p2; mover i stays farther than `radius`.
  bool MoverClear(int i, const Vec2& p1, double s1, const Vec2& p2, double s2, double radius) const;
  /// Builds mover_paths_ and mover_outlines_ from movers_.
  void InitMovers();
  /// MoverClear for every mover.
  bool MoversClear(const Vec2& p1, double s1, const Vec2& p2, double s2, double radius) const;

  struct Impl;
  Bounds bounds_;
  double robot_radius_;
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<Impl> impl_;
  std::vector<MovingObstacle> movers_;
  std::vector<MoverPath> mover_paths_;
  std::vector<std::vector<Vec2>> mover_outlines_;  ///< boxes and polygons, counter-clockwise
};

}  // namespace planbench::geometry
