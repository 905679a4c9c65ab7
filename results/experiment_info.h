#pragma once
/// What the report knows about an experiment besides its records: the scenes (for the maps in
/// the figures and the OMPL logs), the configurations with their families and parameters, the
/// planned runs and the methods that were asked for but are not in this build. The runner writes
/// it to DIR/experiment.json so that a report can be rebuilt from DIR alone.

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "geometry/scene_spec.h"
#include "geometry/shapes.h"
#include "method/budget.h"

namespace planbench::results {

/// One configuration of the experiment: a method with its options, under its label.
struct ConfigInfo {
  std::string label;
  std::string method;
  /// "grid" (lattice search), "sampling" (sampling-based planners), "reactive" (dwa: a local
  /// planner acting step by step), "learner", or "test".
  std::string family;
  bool anytime = false;
  bool kinematic = false;
  std::map<std::string, std::string> settings;  ///< what the experiment set
  std::map<std::string, std::string> params;    ///< every parameter the method runs with
  bool smooth = false;
  method::Budget budget;
  bool transfers = false;        ///< Capabilities::transfers: trains on some scenes, solves others
  std::string policy_parameter;  ///< what loads a learner's policy ("" for a planner)
  std::string train_set;         ///< the TrainSetInfo it trained on; "" when it did not
};

/// A set of train scenes (an experiment file's `train_scenes:`).
struct TrainSetInfo {
  std::string name;                  ///< NAME-train: the `scene` of its training records
  std::vector<std::string> scenes;   ///< the train scenes' names
  std::vector<std::string> sources;  ///< and what the file said of each
};

/// A configuration the experiment asked for whose method is not in this build.
struct MissingConfig {
  std::string label;
  std::string method;
  std::string where;  ///< FILE:LINE of its entry
};

/// What identifies a run: its configuration's label, its scene and its seed.
struct RunKey {
  std::string label;
  std::string scene;
  uint64_t seed = 0;
};

/// The experiment as the report sees it.
struct ExperimentInfo {
  std::string name;
  std::string file;
  std::vector<geometry::SceneSpec> scenes;
  std::vector<ConfigInfo> configs;
  std::vector<MissingConfig> missing;
  std::vector<RunKey> runs;  ///< every planned run
  std::vector<TrainSetInfo> train_sets;
  std::vector<RunKey> trainings;  ///< every planned training run (scene: its set's name)

  /// The configuration of a label, or null.
  const ConfigInfo* Config(const std::string& label) const;
  /// The scene of a name, or null.
  const geometry::SceneSpec* Scene(const std::string& name) const;
};

/// DIR/experiment.json and back. FromJson throws std::runtime_error on a malformed file.
nlohmann::json ToJson(const ExperimentInfo& info);
ExperimentInfo ExperimentInfoFromJson(const nlohmann::json& json);

}  // namespace planbench::results
