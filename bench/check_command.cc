// `planbench check SCENE`: validates a scene and prints a one-line summary, then one line for
// each moving obstacle.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "bench/commands.h"
#include "bench/scene_options.h"
#include "geometry/world.h"
#include "maps/lattice.h"
#include "maps/scene.h"

namespace planbench::bench {

void AddCheckCommand(CLI::App* app) {
  auto args = std::make_shared<SceneArgs>();
  auto* cmd = app->add_subcommand("check", "validate a scene and print a one-line summary");
  args->AddTo(cmd);
  cmd->callback([args] {
    try {
      const maps::Scene scene = args->Load();
      const auto world = scene.BuildWorld();
      std::cout << scene.name << ": bounds [" << scene.bounds.x_min << ", " << scene.bounds.x_max
                << "] x [" << scene.bounds.y_min << ", " << scene.bounds.y_max << "], "
                << scene.obstacles.size() << " obstacles, ";
      if (!scene.moving.empty()) std::cout << scene.moving.size() << " moving obstacles, ";
      if (scene.has_query) {
        std::cout << "start " << (world->IsValid(scene.start) ? "valid" : "invalid") << ", goal "
                  << (world->IsValid(scene.goal) ? "valid" : "invalid") << ", ";
      } else {
        std::cout << "no start and goal, ";
      }
      const maps::Lattice lattice(scene.MakeProblem(world));
      std::cout << lattice.num_states() << " valid lattice points of " << lattice.num_cells()
                << " (spacing " << scene.lattice_spacing << ")\n";
      // One line a mover: its shape and where it is at t = 0, and how it moves.
      for (size_t i = 0; i < scene.moving.size(); ++i) {
        std::cout << "  moving " << i + 1 << ": " << geometry::DescribeShape(scene.moving[i].shape)
                  << ", " << geometry::DescribeMotion(scene.moving[i]) << "\n";
      }
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("check"));
    }
  });
}

}  // namespace planbench::bench
