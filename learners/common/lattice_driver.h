#pragma once
/// The one Solve of the lattice learners (q-learning, dqn, ddqn, pdqn, a3c, hrl-ddpg's high
/// level): a learner gives its agent and its policy file, the driver runs the skeleton they share:
///   forecast the MDP's set-up against the budget, build the MDP, refuse what cannot be learned,
///   read the policy file (when one is loaded), make the agent, then either load the policy into
///   it or train it until the convergence rule holds (TrainingLog), roll the greedy policy out,
///   attach its path, save the policy (when asked), and fill the status and notes.
/// Each step that differs between learners is a hook of LatticeSolveParts with the common
/// behaviour as its default.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/problem.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/lattice_options.h"
#include "learners/common/policy_file.h"
#include "learners/common/q_network_file.h"
#include "method/method.h"

namespace planbench::learners {

/// The lattice shape a policy file must have for `problem` under `options`, computed as the
/// MDP would build it (maps::Lattice's extent) without building it.
PolicyShape LatticeShape(const geometry::Problem& problem, const LatticeMdpOptions& options);

/// What Method::CheckProblem says of a `policy` file for `problem`: "" when `path` is empty or
/// the header that `read` reads has the problem's lattice shape; otherwise why (file and shape).
/// The header read goes to `header` when given (for a learner's further checks).
std::string CheckPolicyShape(const std::string& path, PolicyHeader (*read)(const std::string&),
                             const geometry::Problem& problem, const LatticeMdpOptions& options,
                             PolicyHeader* header = nullptr);

/// A learner's policy file: how it is read, put into the agent and written.
class PolicyFileAdapter {
 public:
  virtual ~PolicyFileAdapter() = default;
  /// Reads the file at `path` before the agent is made, throwing method::ConfigError when it
  /// cannot be read or does not fit the problem (a table of another shape, scene or goal).
  virtual void Read(const std::string& path, const geometry::Problem& problem,
                    const PolicyShape& shape) = 0;
  /// Puts what Read read into the agent (a network file is checked against the agent's layers
  /// and features here); returns the scene the policy was saved on.
  virtual std::string Install() = 0;
  /// Writes the agent's policy to `path`, with the run's `settings` (PolicySettings).
  virtual void Save(const std::string& path, const geometry::Problem& problem,
                    const PolicyShape& shape,
                    const std::map<std::string, std::string>& settings) = 0;
};

/// A policy file that is a table of Q-values (q-learning's Q-table, hrl-ddpg's option table):
/// Read keeps the scene and the values, Install moves them into the agent's table.
class TablePolicyFile : public PolicyFileAdapter {
 public:
  /// The agent's table, which Install fills and Save writes.
  void Bind(std::vector<double>* table) { table_ = table; }
  std::string Install() override {
    *table_ = std::move(values_);
    return scene_;
  }

 protected:
  std::vector<double>* table_ = nullptr;
  std::string scene_;           ///< what Read read
  std::vector<double> values_;  ///< what Read read
};

/// A policy file that is a network file (q_network_file.h: dqn's Q-network, a3c's actor and
/// critic): Read parses it, Install checks its shape, layers and features against the agent's
/// and loads its parameters.
class NetworkPolicyFile : public PolicyFileAdapter {
 public:
  /// What the file says of the agent, and how its parameters go in and out.
  struct Agent {
    std::string network;  ///< the layers (nn::MlpShape::ToString; a3c: actor+critic)
    std::vector<std::string> features;
    std::function<void(const std::vector<float>&)> load;
    std::function<std::vector<float>()> parameters;
  };
  explicit NetworkPolicyFile(std::string method) : method_(std::move(method)) {}
  void Bind(Agent agent) { agent_ = std::move(agent); }
  void Read(const std::string& path, const geometry::Problem& problem,
            const PolicyShape& shape) override;
  std::string Install() override;
  void Save(const std::string& path, const geometry::Problem& problem, const PolicyShape& shape,
            const std::map<std::string, std::string>& settings) override;

 private:
  /// The file the agent would write on `problem` (no parameters).
  QNetworkFile Describe(const std::string& scene, const PolicyShape& shape) const;

  std::string method_;
  Agent agent_;
  std::string path_;  ///< what Read read
  PolicyShape shape_;
  QNetworkFile loaded_;
};

/// What a lattice learner gives the driver for one Solve: its agent (made here, kept by the
/// parts), its policy file and the steps of its own. The defaults are the common behaviour.
class LatticeSolveParts {
 public:
  virtual ~LatticeSolveParts() = default;
  /// Makes the agent on `mdp`; null when it cannot be made, with `result` filled (a status, a
  /// note and the planning time): the driver then returns the result as it is.
  virtual LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point t0,
                                  method::MethodResult* result) = 0;
  /// The policy file adapter, bound to the agent that MakeAgent makes.
  virtual PolicyFileAdapter& policy_file() = 0;
  /// The phase that OutOfTime names when the budget ended while the agent was made; null for
  /// a learner whose agent costs nothing to make (not checked).
  virtual const char* agent_phase() const { return nullptr; }
  /// Records what the agent is (extra keys), loaded or trained.
  virtual void RecordSetup(Clock::time_point /*t0*/, method::MethodResult* /*result*/) {}
  /// Before training (dqn's pre-training); false when the budget ended (result filled).
  virtual bool BeforeTraining(const method::Budget& /*budget*/, Clock::time_point /*t0*/,
                              method::MethodResult* /*result*/) {
    return true;
  }
  /// After training: the agent's counters.
  virtual void AfterTraining(method::MethodResult* /*result*/) {}
  /// After the policy was loaded instead of trained.
  virtual void AfterLoading(method::MethodResult* /*result*/) {}
  /// Whether the agent comes with its policy (a Python policy evaluated without a trainer): it
  /// is then neither read from a file nor trained, and its greedy rollout is judged as a loaded
  /// policy's, by the same rule (FinishLoadedResult).
  virtual bool given() const { return false; }
  /// After a given policy was taken as it is (given()).
  virtual void AfterGiven(method::MethodResult* /*result*/) {}
  /// The greedy rollout that is the result, with its path: by default the agent's
  /// GreedyRollout through AttachGreedyPath.
  virtual const Rollout& FinalRollout(const geometry::Problem& problem, const LatticeMdp& mdp,
                                      method::MethodResult* result);
  /// The last word, after the status (a note).
  virtual void Conclude(method::MethodResult* /*result*/) {}

 protected:
  /// The agent that MakeAgent made.
  LatticeAgent* agent_ = nullptr;
};

/// The parts of a learner whose policy is a network file (dqn, ddqn, pdqn, a3c): making its
/// state features and networks is a set-up phase of its own.
class NetworkSolveParts : public LatticeSolveParts {
 public:
  explicit NetworkSolveParts(std::string method) : file_(std::move(method)) {}
  PolicyFileAdapter& policy_file() override { return file_; }
  const char* agent_phase() const override {
    return "while the state features and networks were made";
  }

 protected:
  NetworkPolicyFile file_;
};

/// The configuration of one lattice learner's Solve.
struct LatticeSolveConfig {
  const LatticeLearnerOptions& lattice;
  const std::string& policy;  ///< load the policy from here instead of training ("" = train)
  const std::string& save;    ///< write the policy here ("" = not saved)
  std::map<std::string, std::string> settings;  ///< PolicySettings of the method's parameters
};

/// The configuration of a method whose options have `lattice`, `policy` and `save` (every
/// lattice learner's *MethodOptions), with the settings of its parameters.
template <class MethodOptions>
LatticeSolveConfig SolveConfig(const MethodOptions& options, const method::ParamSet& params) {
  return {options.lattice, options.policy, options.save, PolicySettings(params.Values())};
}

/// The lattice learners' Solve (the file comment). Throws method::ConfigError when the policy
/// file does not fit the problem.
method::MethodResult SolveOnLattice(const geometry::Problem& problem, const method::Budget& budget,
                                    const LatticeSolveConfig& config, LatticeSolveParts& parts);

}  // namespace planbench::learners
