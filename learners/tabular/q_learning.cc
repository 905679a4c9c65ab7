#include "learners/tabular/q_learning.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include "learners/common/lattice_driver.h"
#include "learners/tabular/q_table.h"
#include "method/errors.h"

namespace planbench::learners {

std::string QLearningOptions::Validate() const {
  if (!(learning_rate > 0.0 && learning_rate <= 1.0)) return "learning_rate must be in (0, 1]";
  if (replay_sweeps < 0) return "replay_sweeps must be >= 0";
  return "";
}

QLearner::QLearner(const LatticeMdp& mdp, const EpisodeOptions& episodes, QLearningOptions options,
                   uint64_t seed)
    : mdp_(mdp),
      options_(options),
      discount_(mdp.options().discount),
      rng_(seed),
      exploration_(episodes.exploration),
      q_(mdp.InitialQ()),
      max_steps_(episodes.max_episode_steps > 0 ? episodes.max_episode_steps
                                                : mdp.lattice().num_states()),
      roller_(mdp) {}

void QLearner::Update(int s, int a) {
  const int num_actions = mdp_.num_actions();
  double* q = q_.data();
  const LatticeMdp::Transition& tr = mdp_.Step(s, a);
  double target = tr.reward;
  if (tr.outcome == LatticeMdp::kMoved) {
    // Goal and collision are terminal: no bootstrap from them.
    const double* next = q + static_cast<size_t>(tr.next) * num_actions;
    double best = next[0];
    for (int b = 1; b < num_actions; ++b) best = std::max(best, next[b]);
    target += discount_ * best;
  }
  double& value = q[static_cast<size_t>(s) * num_actions + a];
  value += options_.learning_rate * (target - value);
}

EpisodeStats QLearner::TrainEpisode(long episode) {
  exploration_.BeginEpisode(episode);
  EpisodeStats stats;
  const int num_actions = mdp_.num_actions();
  const bool replay = options_.replay_sweeps > 0;
  episode_.clear();
  int s = mdp_.start_state();
  for (long t = 0; t < max_steps_; ++t) {
    const int a =
        exploration_.Select(q_.data() + static_cast<size_t>(s) * num_actions, num_actions, rng_);
    Update(s, a);
    if (replay) episode_.emplace_back(s, a);
    const LatticeMdp::Transition& tr = mdp_.Step(s, a);
    stats.return_ += tr.reward;
    ++stats.steps;
    if (tr.outcome != LatticeMdp::kMoved) {
      stats.reached_goal = tr.outcome == LatticeMdp::kGoal;
      stats.collided = tr.outcome == LatticeMdp::kCollision;
      break;
    }
    s = tr.next;
  }
  for (int sweep = 0; sweep < options_.replay_sweeps; ++sweep) {
    for (auto it = episode_.rbegin(); it != episode_.rend(); ++it) Update(it->first, it->second);
  }
  return stats;
}

const Rollout& QLearner::GreedyRollout() {
  const int num_actions = mdp_.num_actions();
  const double* q = q_.data();
  return roller_.Run([q, num_actions](int s) {
    return ArgMax(q + static_cast<size_t>(s) * num_actions, num_actions);
  });
}

QLearningMethod::QLearningMethod() {
  options_.lattice = ConditionPreset(Condition::kM1);
  auto& p = params();
  // The shared parameters keep their defaults: they are this learner's tuned setting.
  options_.lattice.Declare(p);
  QLearningOptions& o = options_.learner;
  p.Declare("learning_rate", &o.learning_rate, "alpha in (0, 1]", AboveAtMost(0.0, 1.0));
  p.Declare(
      "replay_sweeps", &o.replay_sweeps,
      "backward replays of each episode's transitions at its end (0 = plain online Q-learning)",
      IntWithin(0, 100));
  p.Declare("save", &options_.save,
            "save the trained Q-table to this file (planbench plan --save)");
  p.Declare("policy", &options_.policy,
            "load the Q-table from this file instead of training (--policy)");
}

method::Capabilities QLearningMethod::capabilities() const {
  method::Capabilities c;
  c.learns = true;
  return c;
}

std::string QLearningMethod::Validate() const {
  std::string bad = options_.lattice.Validate();
  if (bad.empty()) bad = options_.learner.Validate();
  if (!bad.empty()) return bad;
  return CheckPolicyParameter(options_.policy, ReadQTableHeader, name());
}

namespace {

/// q-learning's policy file: the Q-table (q_table.h).
class QTablePolicy : public TablePolicyFile {
 public:
  explicit QTablePolicy(std::string method) : method_(std::move(method)) {}
  void Read(const std::string& path, const geometry::Problem& /*problem*/,
            const PolicyShape& shape) override {
    QTableFile file = LoadQTable(path, shape, method_);
    scene_ = std::move(file.scene);
    values_ = std::move(file.values);
  }
  void Save(const std::string& path, const geometry::Problem& problem, const PolicyShape& shape,
            const std::map<std::string, std::string>& settings) override {
    QTableFile file;
    file.method = method_;
    file.scene = problem.scene_name;
    file.shape = shape;
    file.settings = settings;
    file.values = *table_;
    SaveQTable(path, file);
  }

 private:
  std::string method_;
};

/// One Solve of q-learning: the agent and its table.
class QLearningParts : public LatticeSolveParts {
 public:
  QLearningParts(const QLearningMethodOptions& options, const std::string& method, uint64_t seed)
      : options_(options), file_(method), seed_(seed) {}
  LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point /*t0*/,
                          method::MethodResult* /*result*/) override {
    agent_ = &learner_.emplace(mdp, options_.lattice.episodes, options_.learner, seed_);
    file_.Bind(&learner_->q());
    return agent_;
  }
  PolicyFileAdapter& policy_file() override { return file_; }
  void RecordSetup(Clock::time_point t0, method::MethodResult* result) override {
    result->extra["setup_s"] = SecondsSince(t0);
  }

 private:
  const QLearningMethodOptions& options_;
  QTablePolicy file_;
  uint64_t seed_;
  std::optional<QLearner> learner_;
};

}  // namespace

std::string QLearningMethod::CheckProblem(const geometry::Problem& problem) const {
  return CheckPolicyShape(options_.policy, ReadQTableHeader, problem, options_.lattice.mdp);
}

method::MethodResult QLearningMethod::Solve(const geometry::Problem& problem,
                                            const method::Budget& budget, uint64_t seed) {
  QLearningParts parts(options_, name(), seed);
  return SolveOnLattice(problem, budget, SolveConfig(options_, params()), parts);
}

method::MethodInfo QLearningInfo() {
  return {"q-learning",
          "tabular Q-learning on the lattice MDP (epsilon-greedy / Boltzmann, potential field), "
          "Table 1 conditions by actions/step/headings/potential_field",
          [] { return std::unique_ptr<method::Method>(new QLearningMethod()); }};
}

}  // namespace planbench::learners
