#pragma once
/// The environments' cores, shared by the single (env_bindings.cc) and vector
/// (vec_env_bindings.cc) forms: the options parsed from Python settings with the parameter
/// names and checks of ddpg and the lattice learners, and the drive and lattice MDPs built on a
/// scene.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "bench/python/bindings.h"
#include "learners/common/lattice_options.h"
#include "learners/env/drive_env.h"
#include "learners/env/lattice_features.h"
#include "learners/env/lattice_mdp.h"
#include "method/params.h"

namespace planbench::python {

/// How a step ended, as the info's `reason` says it ("" while moving).
enum Outcome : int8_t { kMoving = 0, kGoal = 1, kCollision = 2, kTimeLimit = 3 };
const char* ReasonName(int outcome);

/// ddpg's environment options (DriveEnvOptions, its defaults) with `params` set by name;
/// method::ConfigError with the ParamSet's message ("did you mean ...") when refused.
learners::DriveEnvOptions DriveOptions(const pybind11::dict& params);
/// A DriveEnv on the scene, refused (ConfigError) where ddpg's Solve would find no path.
std::unique_ptr<learners::DriveEnv> MakeDriveEnv(const ScenePtr& scene,
                                                 const learners::DriveEnvOptions& options);

/// What a lattice setting was built from: its preset and its condition (M1..M6).
struct LatticeChoice {
  std::string preset = "tabular";
  std::string condition;  ///< as resolved: the preset's own (M1, network M4) when not given
};

/// Table 1's lattice options from Python settings: `preset` (tabular: q-learning's shared
/// defaults; network: the DQN family's) and `condition` first, then the lattice learners'
/// parameters by name, declared onto `params` (the MDP, rewards, field, episode cap and
/// convergence window; no exploration or Q-values: the agent is Python's). make("lattice") and
/// evaluate(env="lattice") read the same settings the same way. method::ConfigError when
/// refused, with the ParamSet's message.
void ConfigureLattice(const pybind11::dict& settings, learners::LatticeLearnerOptions* options,
                      method::ParamSet* params, LatticeChoice* choice);

/// The lattice MDP, its features and the episode cap of one scene and setting.
struct LatticeSetup {
  learners::LatticeLearnerOptions options;
  std::unique_ptr<learners::LatticeMdp> mdp;
  std::unique_ptr<learners::LatticeFeatures> features;
  long max_steps = 0;
};
/// Table 1's lattice MDP of the settings that ConfigureLattice reads.
std::shared_ptr<const LatticeSetup> MakeLattice(const ScenePtr& scene,
                                                const pybind11::dict& params);

/// One lattice episode's state (the MDP itself is a table: nothing else changes).
struct LatticeState {
  int state = -1;
  long steps = 0;
  /// Applies `action`; returns the outcome and sets `reward`.
  int Step(const LatticeSetup& setup, int action, double* reward);
};

}  // namespace planbench::python
