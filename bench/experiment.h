#pragma once
/// Experiment files (`planbench-experiment/1`, YAML), read and validated in full before the
/// first run; every error is a method::ConfigError reading `FILE:LINE: what`.
///
/// ```yaml
/// format: planbench-experiment/1     # required, exactly this
/// name: table1                       # required: names the report and the OMPL experiments
/// description: free text             # optional
/// seeds: 30                          # required: N means seeds 1..N; or a list [1, 5, 9] of
///                                    #   distinct integers >= 0
/// budget: {time_limit_s: 10, max_episodes: 5000, memory_limit_mb: 2048}
///                                    # optional, each key optional (defaults: method::Budget)
/// scenes:                            # required unless `include` is given
///   - P1                             # a built-in scene (P1, P2, P3)
///   - maps/room.yaml                 # a scene file (planbench-scene/1, ROS map_server YAML,
///                                    #   MovingAI .map), relative to this file
///   - {generate: {seed: 3, num_boxes: 6}, name: R3}
///                                    # a random scene (maps::GenerateRandomScene); keys: seed
///                                    #   (required), width, height, num_boxes, num_circles,
///                                    #   min_size, max_size, start [x, y], goal [x, y],
///                                    #   goal_tolerance, lattice_spacing, max_attempts,
///                                    #   robot {radius, wheel_base, max_wheel_speed};
///                                    #   name defaults to random-SEED
///   - {file: map.yaml, start: [x, y, theta], goal: [x, y], robot: {radius: 0.105}}
///                                    # a map without a query (ROS map_server YAML), given one;
///                                    #   optional: robot {radius, wheel_base, max_wheel_speed},
///                                    #   tolerance, spacing, name
/// methods:                           # required unless `include` is given
///   - {method: q-learning, label: M1, set: {actions: 4, step: 1}, smooth: false,
///      budget: {time_limit_s: 5}}    # label (default: the method), set (parameters, scalars),
///                                    #   smooth (default false) and budget (overrides keys of
///                                    #   the file's budget) are optional
/// include: [table1.yaml, table2.yaml]  # optional: other experiment files, relative to this one
/// train_scenes: [{generate: {seed: 1}}, {generate: {seed: 2}}]
///                                    # optional: scenes to train on, entries as in `scenes`;
///                                    #   needs test_scenes
/// test_scenes: [{generate: {seed: 1001}}]
///                                    # the scenes the runs solve, entries as in `scenes` (give
///                                    #   scenes or test_scenes, not both)
/// ```
/// With `train_scenes`, each configuration whose method transfers (Capabilities::transfers)
/// first trains once per seed on the train scenes' problems (Method::Train, under its budget, in
/// a child process like a run, recorded with `"kind": "training"` and scene NAME-train, NAME the
/// file's name), saving to OUT/policies/LABEL/seed-N.EXT (EXT: its policy_parameter()); then
/// each of its runs on a test scene loads that file through policy_parameter(). Such an entry
/// may not set that parameter itself. Other methods run on the test scenes as usual. A test
/// scene may not be one of the train scenes (held out), and a label trains on one set only.
/// The runs of a file are every scene x method x seed, under that file's budgets; an included
/// file adds its own runs. A file's `seeds` replace the seeds of everything it includes, so a
/// small CI experiment can include the paper's tables with 3 seeds. A label names one
/// configuration everywhere (the same method, settings, smooth flag and budget in every file
/// that uses it) and a scene name one scene; the same run (label, scene, seed) reached through
/// two files runs once. Labels use letters, digits and - _ . + (they name files and OMPL
/// planners). Method names and settings are checked against the registry (bench::MakeMethod).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bench/closed_loop_options.h"
#include "geometry/problem.h"
#include "maps/scene.h"
#include "method/method.h"
#include "results/experiment_info.h"

namespace planbench::bench {

/// One scene of an experiment.
struct SceneEntry {
  maps::Scene scene;
  std::string source;    ///< what the file said: a built-in name, a path, generator options
  std::string identity;  ///< resolved file or generator options: one name, one identity
  std::string where;     ///< FILE:LINE of its first entry
};

/// One configuration: a method with its settings under a label.
struct MethodEntry {
  std::string method;
  std::string label;
  std::vector<std::string> settings;          ///< "key=value", in file order
  std::map<std::string, std::string> params;  ///< every parameter, after the settings
  method::Capabilities capabilities;
  bool smooth = false;
  method::Budget budget;
  bool time_limit_default =
      false;          ///< no budget gave time_limit_s: the method's (DefaultTimeLimit)
  std::string where;  ///< FILE:LINE of its first entry
  /// The parameter that loads a learner's policy (what Method::Train saved); "" for a planner.
  std::string policy_parameter;
  /// Index into Experiment::train_sets of the set this configuration trains on, or -1 (it runs
  /// with its own settings).
  long train_set = -1;
  /// The entry's `closed_loop:` options: how it drives on a scene with moving obstacles.
  ClosedLoopOptions closed_loop;
};

/// The scenes of a file's `train_scenes:`, trained on as one set.
struct TrainSet {
  std::string name;  ///< NAME-train: the `scene` of its training records
  std::vector<SceneEntry> scenes;
  std::string where;  ///< FILE:LINE of `train_scenes:`
};

/// One training to do before the runs that load what it saves.
struct PlannedTraining {
  size_t method = 0;  ///< index into Experiment::methods
  uint64_t seed = 0;
};

/// One run to do: indices into Experiment::methods and Experiment::scenes.
struct PlannedRun {
  size_t method = 0;
  size_t scene = 0;
  uint64_t seed = 0;
  /// Index into Experiment::trainings of the training whose policy this run loads, or -1.
  long training = -1;
};

/// An experiment with every include resolved, scenes loaded and methods checked.
struct Experiment {
  std::string name;
  std::string file;
  std::vector<SceneEntry> scenes;
  std::vector<MethodEntry> methods;
  std::vector<PlannedRun> runs;                 ///< in file order: scene, then method, then seed
  std::vector<TrainSet> train_sets;             ///< the files' `train_scenes:`
  std::vector<PlannedTraining> trainings;       ///< in file order: method, then seed
  std::vector<results::MissingConfig> missing;  ///< unknown methods skipped (allow_missing)
};

/// How strictly methods are checked.
struct ExperimentLoadOptions {
  /// Skip configurations whose method is not in the registry (listed in Experiment::missing)
  /// instead of refusing the file. Bad settings of a known method are always an error.
  bool allow_missing_methods = false;
};

/// Reads, resolves and validates an experiment file. Throws method::ConfigError.
Experiment LoadExperiment(const std::string& path, const ExperimentLoadOptions& options = {});

/// "grid", "sampling", "learner" or "test", from the method's capabilities: how the report
/// groups a method.
std::string MethodFamily(const method::Capabilities& capabilities);

/// Where a training saves its policy: OUT/policies/LABEL/seed-N.EXT, EXT the method's
/// policy_parameter() ("policy", "controller").
std::string PolicyPath(const std::string& out_dir, const MethodEntry& method, uint64_t seed);

/// What the report needs to know about the experiment (written to DIR/experiment.json).
results::ExperimentInfo MakeExperimentInfo(const Experiment& experiment);

}  // namespace planbench::bench
