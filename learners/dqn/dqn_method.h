#pragma once
/// The `dqn`, `ddqn` and `pdqn` methods (Yu, Su & Liao 2020, Sec. 2.4-2.5, Eq. 23-25 and 27):
/// one Method class over DqnAgent with the variant's defaults. `ddqn` is `dqn` with
/// double_q=true; `pdqn` is `dqn` with the potential field of learners/env (potential_field=on:
/// the reward term of Eq. 25, and the field-seeded Q0 as the value of untried pairs and as the
/// network's pre-training target).

#include <cstdint>
#include <string>

#include "learners/common/lattice_options.h"
#include "learners/dqn/dqn_agent.h"
#include "method/method.h"

namespace planbench::learners {

/// Which of the paper's deep Q-learners.
enum class DqnVariant { kDqn, kDdqn, kPdqn };

/// The whole configuration of a deep Q-learner: the one place its parameters and defaults
/// live (DqnMethod declares every parameter onto these fields).
struct DqnMethodOptions {
  LatticeLearnerOptions lattice;  ///< the parameters every lattice learner shares
  DqnOptions agent;               ///< the network, replay, targets, optimism, features
  std::string save;               ///< write the trained network here
  std::string policy;             ///< replay the network saved here instead of training
};

/// The defaults of each variant, in one place (learners/README.md says why): the network
/// learners' preset (NetworkLearnerPreset: gamma 0.95, collision penalty 30, episodes cut at
/// 200 moves) under M4 for dqn and ddqn, M6 (M4 plus the field, potential_field=on) for pdqn;
/// epsilon 0.1 -> 0 on top of the optimism; ddqn sets double_q. The agent's own defaults are
/// DqnOptions'.
DqnMethodOptions DqnDefaults(DqnVariant variant);

/// A deep Q-learner as a planbench Method: builds the lattice MDP from the shared lattice
/// parameters (the same names as q-learning's), trains DqnAgent until the convergence rule
/// holds, and returns the greedy path. `save=FILE` writes the trained network (the one the
/// greedy rollouts use) and `policy=FILE` replays a saved one without training
/// (`planbench plan --save/--policy`, q_network_file.h).
class DqnMethod : public method::Method {
 public:
  explicit DqnMethod(DqnVariant variant);
  std::string name() const override;
  method::Capabilities capabilities() const override;
  /// The lattice options' and the agent's checks, the combinations that cannot run or would
  /// silently do nothing (a feature set that gives the network no input, adaptive_lr without
  /// sgd, an optimism margin without optimism, save with policy), and a readable `policy`
  /// header.
  std::string Validate() const override;
  /// "" unless a `policy` network was saved for another lattice shape than the problem's.
  std::string CheckProblem(const geometry::Problem& problem) const override;
  /// Expects a valid configuration (Validate). Throws method::ConfigError when the `policy`
  /// network does not fit the problem (another shape, layers or features) or cannot be read
  /// after all.
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

  const DqnMethodOptions& options() const { return options_; }

 private:
  DqnVariant variant_;
  DqnMethodOptions options_;
};

/// Registry entries.
method::MethodInfo DqnInfo();
method::MethodInfo DdqnInfo();
method::MethodInfo PdqnInfo();

}  // namespace planbench::learners
