#pragma once
// A small hand-checkable world for the lattice MDP tests: 50 x 50 bounds, spacing 5 (10 x 10
// lattice points, i = 0 is invalid: the disc of radius 2 would cross the bounds), one box
// [20, 30] x [20, 30] (points i, j in 4..6 invalid), start (1, 1), goal (1, 9).

#include <memory>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "geometry/world.h"
#include "maps/scene.h"

namespace planbench::testing {

inline geometry::Problem SmallProblem(double start_theta = 0.0,
                                      std::vector<geometry::Obstacle> obstacles = {
                                          geometry::Box{20, 20, 30, 30}}) {
  geometry::Problem p;
  p.world = std::make_shared<geometry::World>(geometry::Bounds{0, 0, 50, 50}, 2.0, obstacles);
  p.robot.radius = 2.0;
  p.start = {5, 5, start_theta};
  p.goal = {5, 45};
  p.goal_tolerance = 1.0;
  p.lattice_spacing = 5.0;
  p.scene_name = "small";
  return p;
}

/// A scene of shared/scenes (P1, P2, P3) with its problem (which holds the scene's world).
struct SharedScene {
  maps::Scene scene;
  geometry::Problem problem;
};

inline SharedScene LoadSharedScene(const std::string& name) {
  SharedScene l;
  l.scene = maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + name + ".yaml");
  l.problem = l.scene.MakeProblem(l.scene.BuildWorld());
  return l;
}

}  // namespace planbench::testing
