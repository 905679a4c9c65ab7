#pragma once
// Shared helpers of the planner tests: the paper's scenes, an enclosed-goal scene, and the
// exact (FCL-independent) check of a returned path.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "geometry/world.h"
#include "maps/scene.h"
#include "method/method.h"
#include "support/exact_geometry.h"

namespace planbench::testing {

/// Shortest collision-free lengths of the paper's scenes (visibility graphs of the inscribed
/// and circumscribed C-obstacles): P1 340.1, and after P2 and P3 were widened for step-3 moves
/// (issue 8) P2 283.05-283.08, P3 447.6-448.0; the midpoints.
inline double ReferenceLength(const std::string& scene) {
  if (scene == "P1") return 340.1;
  if (scene == "P2") return 283.07;
  return 447.8;
}

/// A scene with its world and problem, kept alive together.
struct LoadedScene {
  maps::Scene scene;
  std::shared_ptr<const geometry::World> world;
  geometry::Problem problem;
};

inline LoadedScene Load(const std::string& name_or_path) {
  LoadedScene s;
  s.scene = maps::LoadScene(maps::ResolveScenePath(name_or_path));
  s.world = s.scene.BuildWorld();
  s.problem = s.scene.MakeProblem(s.world);
  return s;
}

/// P1 with the goal corner walled off: the goal is a valid pose that no path reaches.
inline const char* kEnclosedGoalScene = R"(format: planbench-scene/1
name: enclosed
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 5, y: 5, theta: 0}
goal: {x: 5, y: 195, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [0, 40, 120, 55]
  - box: [0, 180, 20, 182]
  - box: [18, 180, 20, 200]
)";

inline LoadedScene LoadEnclosed() {
  LoadedScene s;
  s.scene = maps::ParseScene(kEnclosedGoalScene, "enclosed.yaml");
  s.world = s.scene.BuildWorld();
  s.problem = s.scene.MakeProblem(s.world);
  return s;
}

/// The run record's promise, checked by exact planar distances: the path starts at the start,
/// ends within the goal tolerance, and every pose and segment keeps the disc clear.
inline ::testing::AssertionResult ExactlyCollisionFree(const geometry::Problem& problem,
                                                       const geometry::Path& path) {
  if (path.empty()) return ::testing::AssertionFailure() << "empty path";
  if (geometry::Distance(path.front(), problem.start) > 1e-6) {
    return ::testing::AssertionFailure() << "does not start at the start";
  }
  if (!problem.InGoal(path.back())) {
    return ::testing::AssertionFailure()
           << "ends at (" << path.back().x << ", " << path.back().y << "), outside the goal region";
  }
  const auto& w = *problem.world;
  if (path.size() == 1) {
    return ExactIsValid(path[0].position(), w.robot_radius(), w.bounds(), w.obstacles())
               ? ::testing::AssertionSuccess()
               : ::testing::AssertionFailure() << "single pose collides";
  }
  for (size_t i = 1; i < path.size(); ++i) {
    if (!ExactSegmentFree(path[i - 1].position(), path[i].position(), w.robot_radius(), w.bounds(),
                          w.obstacles())) {
      return ::testing::AssertionFailure()
             << "segment " << i - 1 << " (" << path[i - 1].x << ", " << path[i - 1].y << ") -> ("
             << path[i].x << ", " << path[i].y << ") collides";
    }
  }
  return ::testing::AssertionSuccess();
}

/// Median of a non-empty vector.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace planbench::testing
