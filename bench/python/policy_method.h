#pragma once
/// A Python policy as a planbench method (planbench.evaluate), so that its runs go through
/// bench::SolveAndRecord like every built-in method's: ddpg's executor on the drive
/// environment (the noise-free rollout from the start, its driven trajectory as the path) and,
/// with a trainer, ddpg's episode loop bookkeeping (ContinuousTrainingLog: the learning curve,
/// the common convergence rule on noise-free evaluations every eval_interval episodes, the
/// training time). Solve calls into Python, so it runs with the GIL held.

#include <pybind11/pybind11.h>

#include <string>

#include "learners/common/convergence.h"
#include "learners/env/drive_env.h"
#include "method/method.h"

namespace planbench::python {

/// The method: `policy(obs) -> action` and, optionally, `train(scene_name, seed, log)`.
class PolicyMethod : public method::Method {
 public:
  struct Options {
    learners::DriveEnvOptions env;
    learners::TrajectoryConvergenceOptions convergence;
  };
  PolicyMethod(pybind11::object policy, pybind11::object train);

  std::string name() const override { return "python"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override;
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  Options options_;
  std::string env_ =
      "drive";  ///< in the record's params, beside env=lattice's (lattice_policy_method.h)
  pybind11::object policy_, train_;
};

}  // namespace planbench::python
