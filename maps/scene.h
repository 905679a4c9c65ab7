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

/// The largest coordinate or size a scene may give (world units): beyond it the collision
/// checks' squares lose all precision (and 1e300 overflows them).
constexpr double kMaxSceneCoordinate = 1e6;
/// The largest start heading accepted, in radians (any angle is within it).
constexpr double kMaxTheta = 1000.0;
/// The largest lattice (points) a scene may ask for: 1024 x 1024. The grid methods and learners
/// hold a few tables of this size; the lattice of P1 has 40 x 40.
constexpr long kMaxLatticePoints = 1L << 20;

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
/// (with `image:`) or a MovingAI `.map`. Throws method::ConfigError (`FILE:LINE: what`).
Scene LoadScene(const std::string& path, const LoadOptions& options = {});

/// Parses `planbench-scene/1` text; `file` names it in error messages.
Scene ParseScene(const std::string& text, const std::string& file);

/// Checks the scene's rules that need geometry (start and goal valid poses, inside the bounds).
/// Throws method::ConfigError naming the problem.
void ValidateQuery(const Scene& scene, const geometry::World& world);

/// Why no method can run on the scene yet ("" when one can): a scene with moving obstacles needs
/// closed-loop driving, which is not implemented yet (issue 20). `plan` and `run` refuse such a
/// scene with this message (exit 2) rather than plan around its obstacles' poses at t = 0.
std::string MovingObstaclesProblem(const Scene& scene);

/// What is wrong with the scene's lattice size (more than kMaxLatticePoints points), or "".
std::string LatticeSizeProblem(const geometry::SceneSpec& scene);

/// Names of the built-in scenes: the paper's P1, P2, P3, compiled in from shared/scenes, and the
/// dynamic D1, D2, D3 and crossing, compiled in from experiments/scenes.
std::vector<std::string> BuiltinSceneNames();
/// Whether `name` is a built-in scene's name.
bool IsBuiltinScene(const std::string& name);
/// The built-in scenes' text by name (generated at build time, cmake/embed_scenes.cmake).
const std::map<std::string, std::string>& EmbeddedScenes();
/// With PLANBENCH_SHARED_DIR set, P1, P2 or P3 resolves to that folder's scenes/NAME.yaml;
/// anything else (and a built-in name without it, which LoadScene reads from the binary) is
/// returned unchanged.
std::string ResolveScenePath(const std::string& name_or_path);

}  // namespace planbench::maps
