#pragma once
/// A planning scene: the world, the robot, the query and the lattice of the grid learners.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "geometry/scene_spec.h"
#include "geometry/shapes.h"

namespace planbench::geometry {
class World;
}

namespace planbench::maps {

/// A loaded scene: its data (geometry::SceneSpec) and how to build its world and problem.
struct Scene : geometry::SceneSpec {
  bool has_query = true;  ///< false for a map loaded without start and goal

  /// Builds the FCL collision world of this scene.
  std::shared_ptr<const geometry::World> BuildWorld() const;
  /// The planning problem of this scene over `world` (built by BuildWorld()).
  geometry::Problem MakeProblem(std::shared_ptr<const geometry::World> world) const;
};

/// Options for loading maps that carry no robot or query (ROS maps, MovingAI maps).
struct LoadOptions {
  std::optional<geometry::Robot> robot;
  std::optional<geometry::Pose2> start;
  std::optional<geometry::Vec2> goal;
  std::optional<double> goal_tolerance;
  std::optional<double> lattice_spacing;
  bool unknown_is_free = false;  ///< ROS maps: treat unknown cells as free (default occupied)
  int scenario_index = 0;        ///< MovingAI: which problem of the .scen file
  std::string scenario_file;     ///< MovingAI: the .scen file (default: MAP.map.scen if present)
};

/// Loads a scene from a file, by its kind: a `planbench-scene/1` YAML file, a ROS map_server YAML
/// (with `image:`) or a MovingAI `.map`. Throws geometry::ConfigError (`FILE:LINE: what`).
Scene LoadScene(const std::string& path, const LoadOptions& options = {});

/// Parses `planbench-scene/1` text; `file` names it in error messages.
Scene ParseScene(const std::string& text, const std::string& file);

/// Checks the scene's rules that need geometry (start and goal valid poses, inside the bounds).
/// Throws geometry::ConfigError naming the problem.
void ValidateQuery(const Scene& scene, const geometry::World& world);

/// Names of the built-in scenes: the paper's P1, P2, P3, compiled in from shared/scenes.
std::vector<std::string> BuiltinSceneNames();
/// Whether `name` is a built-in scene's name.
bool IsBuiltinScene(const std::string& name);
/// The built-in scenes' text by name (generated at build time, cmake/embed_scenes.cmake).
const std::map<std::string, std::string>& EmbeddedScenes();
/// With PLANBENCH_SHARED_DIR set, a built-in name resolves to that folder's scenes/NAME.yaml;
/// anything else (and a built-in name without it, which LoadScene reads from the binary) is
/// returned unchanged.
std::string ResolveScenePath(const std::string& name_or_path);

}  // namespace planbench::maps
