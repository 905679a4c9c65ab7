#pragma once
/// A Python policy on the lattice MDP as a planbench method (planbench.evaluate with
/// env="lattice"): the lattice learners' own Solve (learners::SolveOnLattice) with the Python
/// policy as the agent, so that the set-up checks, the greedy rollout from the start, its path
/// of lattice poses, the metrics, the status rule and, with a trainer, the training log and
/// the convergence rule (learners::TrainingLog) are q-learning's and dqn's, not a copy of them.
/// The policy sees make("lattice")'s observation (the DQN family's state features) and returns
/// a discrete action. Solve calls into Python, so it runs with the GIL held.

#include <pybind11/pybind11.h>

#include <string>

#include "bench/python/envs.h"
#include "method/method.h"

namespace planbench::python {

/// The method: `policy(obs) -> action index` and, optionally, `train(scene_name, seed, log)`,
/// on the lattice MDP of `settings` (make("lattice")'s: preset, condition, then the lattice
/// learners' parameters). The settings are read when it is made (method::ConfigError).
class LatticePolicyMethod : public method::Method {
 public:
  LatticePolicyMethod(pybind11::object policy, pybind11::object train,
                      const pybind11::dict& settings);

  std::string name() const override { return "python"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override { return options_.Validate(); }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  learners::LatticeLearnerOptions options_;
  LatticeChoice choice_;
  std::string env_ = "lattice";
  pybind11::object policy_, train_;
};

/// planbench._core.LatticeTrainingLog (lattice_policy_method.cc).
void BindLatticeTrainingLog(pybind11::module_& m);

}  // namespace planbench::python
