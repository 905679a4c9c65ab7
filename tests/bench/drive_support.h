#pragma once
// One closed-loop run of a registered method on a built-in scene, for the closed-loop tests.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bench/closed_loop.h"
#include "bench/registry.h"
#include "maps/scene.h"

namespace planbench::bench::testing {

/// The record of `method_name` driven on the built-in `scene_name`, seed 1, with `budget`
/// (by default 60 s) and `options`.
inline nlohmann::json DriveBuiltIn(
    const std::string& scene_name, const std::string& method_name, ClosedLoopOptions options = {},
    method::Budget budget = [] {
      method::Budget b;
      b.time_limit_s = 60;
      return b;
    }()) {
  const maps::Scene scene = maps::LoadScene(scene_name);
  const auto world = scene.BuildWorld();
  const auto problem = scene.MakeProblem(world);
  std::string error;
  auto method = MakeMethod(method_name, {}, &error);
  EXPECT_TRUE(method) << error;
  RunSpec spec;
  spec.method = spec.label = method_name;
  spec.scene = scene_name;
  spec.seed = 1;
  spec.budget = budget;
  return RunClosedLoop(*method, problem, spec, options);
}

}  // namespace planbench::bench::testing
