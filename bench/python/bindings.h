#pragma once
/// The pieces of the planbench._core extension (DESIGN.md, "Python"): each file binds one part
/// of the top layer and adds no logic of its own that the CLI lacks.

#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <string>

#include "geometry/problem.h"
#include "maps/scene.h"

namespace planbench::python {

/// A loaded scene with its world and problem, shared by everything made from it (World,
/// environments, plan): a DriveEnv keeps a reference to the problem, so it must not move.
struct SceneHandle {
  maps::Scene scene;
  std::shared_ptr<const geometry::World> world;
  geometry::Problem problem;
};
using ScenePtr = std::shared_ptr<SceneHandle>;

/// Builds the handle of a loaded scene (its world and problem).
ScenePtr MakeHandle(maps::Scene scene);

/// A Python dict of settings ({"dt": 0.25, "distance": "euclidean"}) as the text `--set`
/// gives a ParamSet: numbers in their shortest exact form, booleans as true/false.
std::map<std::string, std::string> SettingsText(const pybind11::dict& params);
/// One value as that text.
std::string SettingText(const pybind11::handle& value);

void BindScenes(pybind11::module_& m);
void BindMethods(pybind11::module_& m);
void BindEnvs(pybind11::module_& m);
void BindVecEnvs(pybind11::module_& m);
void BindEvaluate(pybind11::module_& m);
/// planbench._core.TrainingLog (policy_method.cc).
void BindTrainingLog(pybind11::module_& m);

}  // namespace planbench::python
