#pragma once
/// Command-line options shared by every command that takes a scene.

#include <string>

#include "maps/scene.h"

namespace CLI {
class App;
}

namespace planbench::bench {

/// The scene argument and the options for maps that carry no robot or query.
struct SceneArgs {
  std::string scene;
  std::string start, goal;  ///< "x,y[,theta]" and "x,y"
  double robot_radius = 0.0, wheel_base = 0.0, max_wheel_speed = 0.0, tolerance = 0.0,
         spacing = 0.0;
  bool unknown_free = false;
  int scenario = 0;

  /// Registers the options on a CLI11 sub-command.
  void AddTo(CLI::App* app);
  /// Loads the scene; throws method::ConfigError on bad input.
  maps::Scene Load() const;
};

}  // namespace planbench::bench
