#include "learners/tabular/q_learning.h"

#include <algorithm>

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

method::MethodResult QLearningMethod::Solve(const geometry::Problem& problem,
                                            const method::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  method::MethodResult result;
  const LatticeLearnerOptions& lattice_options = options_.lattice;
  if (RefuseSetupOverBudget(problem, lattice_options.mdp, budget, t0, &result)) return result;
  const LatticeMdp mdp(problem, lattice_options.mdp);
  if (OutOfTime("while the lattice MDP was built", budget, t0, &result)) return result;
  if (RefuseUnlearnable(problem, mdp, t0, &result)) return result;
  const maps::Lattice& lattice = mdp.lattice();
  QLearner agent(mdp, lattice_options.episodes, options_.learner, seed);
  const PolicyShape shape{lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(),
                          lattice.step()};
  result.extra["setup_s"] = SecondsSince(t0);
  result.extra["max_episode_steps"] = static_cast<double>(agent.max_episode_steps());

  bool converged = false;
  const std::string& policy = options_.policy;
  if (!policy.empty()) {
    QTableFile file = LoadQTable(policy, shape, name());
    agent.q() = std::move(file.values);
    NoteLoadedPolicy(policy, file.scene, problem, &result);
  } else {
    converged = TrainUntilConverged(agent, mdp, lattice_options.convergence, budget, t0, &result);
  }

  const Rollout& rollout = agent.GreedyRollout();
  AttachGreedyPath(problem, mdp, rollout, &result);

  if (!options_.save.empty()) {
    QTableFile file;
    file.method = name();
    file.scene = problem.scene_name;
    file.shape = shape;
    file.settings = PolicySettings(params().Values());
    file.values = agent.q();
    SaveQTable(options_.save, file);
  }

  if (policy.empty()) {
    FinishTrainedResult(converged, rollout, t0, &result);
    return result;
  }
  FinishLoadedResult(rollout, t0, &result);
  return result;
}

method::MethodInfo QLearningInfo() {
  return {"q-learning",
          "tabular Q-learning on the lattice MDP (epsilon-greedy / Boltzmann, potential field), "
          "Table 1 conditions by actions/step/headings/potential_field",
          [] { return std::unique_ptr<method::Method>(new QLearningMethod()); }};
}

}  // namespace planbench::learners
