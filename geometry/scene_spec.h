#pragma once
/// What a scene is, as data: bounds, robot, query, lattice and obstacles. maps::Scene adds
/// loading and building the world to it; results/ keeps it for figures and logs (results may
/// include geometry only, DESIGN.md), so one struct serves both and nothing is converted.

#include <string>
#include <vector>

#include "geometry/moving.h"
#include "geometry/pose.h"
#include "geometry/problem.h"
#include "geometry/shapes.h"

namespace planbench::geometry {

/// Everything one scene says (`planbench-scene/1`, a ROS map or a MovingAI problem).
struct SceneSpec {
  std::string name;
  std::string source;  ///< where it came from: a file, a built-in name, generator options
  Bounds bounds;
  Robot robot;
  Pose2 start;
  Vec2 goal;
  double goal_tolerance = 2.5;
  double lattice_spacing = 5.0;
  /// World position of lattice point (0, 0); the scene format puts it at the world origin.
  Vec2 lattice_origin{0.0, 0.0};
  std::vector<Obstacle> obstacles;
  /// The `moving:` obstacles (CONTRACTS.md); empty for a static scene.
  std::vector<MovingObstacle> moving;
};

}  // namespace planbench::geometry
