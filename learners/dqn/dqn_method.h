#pragma once
/// The `dqn`, `ddqn` and `pdqn` methods (Yu, Su & Liao 2020, Sec. 2.4-2.5, Eq. 23-25 and 27):
/// one Method class over DqnAgent with the variant's defaults. `ddqn` is `dqn` with
/// double_q=true; `pdqn` is `dqn` with the potential field of learners/env (potential_field=on:
/// the reward term of Eq. 25, and the field-seeded Q0 as the value of untried pairs and as the
/// network's pre-training target).

#include <cstdint>
#include <string>

#include "geometry/method.h"
#include "learners/common/lattice_params.h"
#include "learners/dqn/dqn_agent.h"

namespace planbench::learners {

/// Which of the paper's deep Q-learners.
enum class DqnVariant { kDqn, kDdqn, kPdqn };

/// A deep Q-learner as a planbench Method: builds the lattice MDP from the shared lattice
/// parameters (the same names as q-learning's), trains DqnAgent until the convergence rule
/// holds, and returns the greedy path. `save=FILE` writes the trained network (the one the
/// greedy rollouts use) and `policy=FILE` replays a saved one without training
/// (`planbench plan --save/--policy`, q_network_file.h).
class DqnMethod : public geometry::Method {
 public:
  explicit DqnMethod(DqnVariant variant);
  std::string name() const override;
  geometry::Capabilities capabilities() const override;
  /// Throws geometry::ConfigError on inconsistent parameters, an unreadable `policy` file or a
  /// network of another shape (the plan command turns it into exit status 2).
  geometry::MethodResult Solve(const geometry::Problem& problem, const geometry::Budget& budget,
                               uint64_t seed) override;

  /// The options the parameters currently describe (throw ConfigError when inconsistent).
  LatticeMdpOptions MdpOptions() const;
  DqnOptions AgentOptions() const;

 private:
  DqnVariant variant_;
  LatticeLearnerParams lattice_;
  std::string hidden_ = "64,64", optimizer_ = "adam", loss_ = "huber";
  double learning_rate_ = 3e-3, momentum_ = 0.9, huber_delta_ = 1.0;
  bool adaptive_lr_ = false;
  int batch_size_ = 32, buffer_size_ = 20000, warmup_steps_ = 32;
  double updates_per_step_ = 4.0;
  bool distinct_replay_ = false;
  int target_update_ = 0;
  double target_tau_ = 0.01, max_grad_norm_ = 10.0;
  double greedy_tolerance_ = 0.0, eval_tau_ = 1e-3;
  bool greedy_optimism_ = true;
  int optimism_visits_ = 1;
  double optimism_margin_ = 0.0;
  bool double_q_ = false;
  bool feature_position_ = true, feature_heading_ = true, feature_rays_ = true;
  bool feature_clearance_ = true;
  int ray_length_ = 3;
  int pretrain_epochs_ = 200;
  double pretrain_goal_ = 1e-4;
  std::string save_, policy_;
};

/// Registry entries.
geometry::MethodInfo DqnInfo();
geometry::MethodInfo DdqnInfo();
geometry::MethodInfo PdqnInfo();

}  // namespace planbench::learners
