#pragma once
/// The `ddpg` method: DdpgAgent on the continuous differential-drive environment (DriveEnv),
/// trained until the continuous convergence rule holds, returning the noise-free rollout's
/// driven trajectory, which is collision-free and kinematically feasible by construction.

#include <cstdint>
#include <string>

#include "learners/ddpg/ddpg_agent.h"
#include "learners/ddpg/ddpg_file.h"
#include "method/method.h"

namespace planbench::learners {

/// DDPG (TD3 refinements as options) as a planbench Method. Every setting lives in
/// `options_`; the constructor declares them. `save=FILE` writes the actor and critics after
/// training, `policy=FILE` drives a saved actor without training (ddpg_file.h).
class DdpgMethod : public method::Method {
 public:
  DdpgMethod();
  std::string name() const override { return "ddpg"; }
  method::Capabilities capabilities() const override;
  /// The options' own checks, and a `policy` file's header against this configuration.
  std::string Validate() const override;
  /// Throws method::ConfigError only when a `policy` file that passed Validate() changed
  /// since (unreadable or of another layout).
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

  /// Learns on several problems with one agent (episode e trains on problem e mod n, so each
  /// gets an equal share), every eval_interval episodes a noise-free rollout on each; kExact
  /// once the convergence rule holds on every problem, else kTimeout at the budget. Writes
  /// the policy file to `save_path`, which `policy=FILE` drives unchanged on other scenes.
  method::TrainingResult Train(const std::vector<const geometry::Problem*>& problems,
                               const method::Budget& budget, uint64_t seed,
                               const std::string& save_path) override;

  const DdpgOptions& options() const { return options_; }

 private:
  /// The header a policy file must have for this configuration.
  DdpgFile ExpectedFile(const std::string& scene) const;
  /// Writes `agent`'s evaluation actor and critics with this run's settings to `path`.
  void SavePolicy(const DdpgAgent& agent, DdpgFile file, const std::string& path) const;

  DdpgOptions options_;
};

/// Registry entry.
method::MethodInfo DdpgInfo();

}  // namespace planbench::learners
