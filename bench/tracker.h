#pragma once
/// A path tracker for the differential drive: how the replanning executor (bench/replanner.h) and
/// a lattice learner's static path are driven in closed loop.

#include "geometry/diff_drive.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::bench {

/// Pure pursuit (Coulter, "Implementation of the Pure Pursuit Path Tracking Algorithm",
/// CMU-RI-TR-92-01, 1992): steer along the arc through a point `lookahead` ahead on the path,
/// curvature 2 y / (x^2 + y^2) in the robot's frame. Two changes keep the robot on the polyline,
/// whose corners a planner placed at its clearance: the lookahead point never passes the current
/// segment's end vertex, so corners are not cut, and where the point lies more than
/// `rotate_above_rad` off the heading the robot turns in place first (a differential drive
/// can). The speed is capped so that one control step never overshoots the vertex.
class PurePursuit {
 public:
  /// A vertex closer than `reached` is passed (the next segment begins from there).
  PurePursuit(const geometry::Robot& robot, double control_dt, double lookahead,
              double rotate_above_rad = 0.5, double reached = 0.5);

  /// Follows `path` from its first point (a new plan restarts the tracking).
  void SetPath(geometry::Path path);
  bool HasPath() const { return !path_.empty(); }
  const geometry::Path& path() const { return path_; }
  /// The path's vertex the robot heads for now (path().size() once past the end).
  size_t next_vertex() const { return next_; }

  /// Wheel speeds toward the path from `pose`; zero without a path or at its end.
  geometry::WheelSpeeds Track(const geometry::Pose2& pose);

 private:
  geometry::Robot robot_;
  geometry::DiffDriveModel model_;
  double dt_, lookahead_, rotate_above_, reached_;
  geometry::Path path_;
  size_t next_ = 0;  ///< index of the end vertex of the segment being followed
};

}  // namespace planbench::bench
