#pragma once
/// A planning problem: the world, the robot, the start and the goal region. What a method is
/// given besides it (a budget) and what it returns (a status) are method/'s vocabulary.

#include <memory>
#include <string>

#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::geometry {

class World;

/// One planning query: take the robot from `start` to within `goal_tolerance` of `goal`.
struct Problem {
  std::shared_ptr<const World> world;  ///< collision model shared by every method
  Robot robot;
  Pose2 start;
  Vec2 goal;
  double goal_tolerance = 2.5;
  double lattice_spacing = 5.0;   ///< the grid of the lattice methods (maps::Lattice)
  Vec2 lattice_origin{0.0, 0.0};  ///< world position of lattice point (0, 0)
  std::string scene_name;

  /// Whether a pose is within the goal tolerance.
  bool InGoal(const Pose2& p) const;
};

}  // namespace planbench::geometry
