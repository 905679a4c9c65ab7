// `planbench list [--params]`: every method and built-in scene.
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/commands.h"
#include "bench/registry.h"
#include "maps/scene.h"

namespace planbench::bench {

void AddListCommand(CLI::App* app) {
  auto* cmd = app->add_subcommand("list", "every method and built-in scene, one a line");
  auto params = std::make_shared<bool>(false);
  cmd->add_flag(
      "--params", *params,
      "also list each method's parameters (name = default, description), as --set takes them");
  cmd->callback([params] {
    for (const auto& m : AllMethods()) {
      std::cout << "method " << m.name << "  " << m.summary << "\n";
      if (*params) {
        std::cout << "  (default time limit, when no budget gives one: " << m.default_time_limit_s
                  << " s)\n";
        std::cout << m.make()->params().Describe();
      }
    }
    for (const auto& name : maps::BuiltinSceneNames()) std::cout << "scene " << name << "\n";
    SetExitCode(0);
  });
}

}  // namespace planbench::bench
