#pragma once
/// The `a3c` method: asynchronous advantage actor-critic (Mnih et al. 2016; the paper's Eq. 26)
/// on the lattice MDP, with the lattice parameters, rewards, potential-field options,
/// convergence rule and result filling of q-learning and the DQN family.

#include <cstdint>
#include <string>

#include "learners/a3c/a3c_agent.h"
#include "learners/common/lattice_options.h"
#include "method/method.h"

namespace planbench::learners {

/// The whole configuration of `a3c`: the one place its parameters and defaults live.
struct A3cMethodOptions {
  LatticeLearnerOptions lattice;  ///< the parameters every lattice learner shares
  A3cOptions agent;               ///< the networks, n-step returns, entropy bonus, workers
  std::string save;               ///< write the trained actor and critic here
  std::string policy;             ///< replay the actor saved here instead of training
};

/// a3c's defaults, in one place: the DQN family's preset (NetworkLearnerPreset under M4: step 3,
/// 8 headings; gamma 0.95, collision penalty 30, episodes cut at 200 moves), so that
/// learners.yaml compares learners,
/// not set-ups; no epsilon (the policy explores by sampling itself). The agent's own defaults
/// are A3cOptions'.
A3cMethodOptions A3cDefaults();

/// a3c as a planbench Method. `save=FILE` writes the actor and the critic in the network file
/// format (`planbench-qnet/1`, network "ACTOR+CRITIC"); `policy=FILE` replays the saved actor's
/// greedy policy without training.
class A3cMethod : public method::Method {
 public:
  A3cMethod();
  std::string name() const override { return "a3c"; }
  method::Capabilities capabilities() const override;
  /// The lattice options' and the agent's checks; refuses what a3c cannot use (the potential
  /// field's seeded Q-values), save with policy, and an unreadable `policy` header. (It
  /// declares no exploration parameter, q_init or field_init_gain: LatticeLearnerOptions::Uses.)
  std::string Validate() const override;
  /// "" unless a `policy` file was saved for another lattice shape than the problem's.
  std::string CheckProblem(const geometry::Problem& problem) const override;
  /// Expects a valid configuration. Throws method::ConfigError when the `policy` file does not
  /// fit the problem (another shape, networks or features).
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

  const A3cMethodOptions& options() const { return options_; }

 private:
  A3cMethodOptions options_;
};

/// Registry entry.
method::MethodInfo A3cInfo();

}  // namespace planbench::learners
