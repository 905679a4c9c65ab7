#include "learners/tabular/q_learning.h"

#include <algorithm>

#include "geometry/errors.h"
#include "learners/tabular/q_table.h"

namespace planbench::learners {

std::string QLearningOptions::Validate() const {
  if (!(learning_rate > 0.0 && learning_rate <= 1.0)) return "learning_rate must be in (0, 1]";
  if (!(discount >= 0.0 && discount <= 1.0)) return "discount must be in [0, 1]";
  if (max_episode_steps < 0) return "max_episode_steps must be >= 0";
  if (replay_sweeps < 0) return "replay_sweeps must be >= 0";
  std::string bad = exploration.Validate();
  if (!bad.empty()) return bad;
  return convergence.Validate();
}

QLearner::QLearner(const LatticeMdp& mdp, QLearningOptions options, uint64_t seed)
    : mdp_(mdp),
      options_(options),
      rng_(seed),
      exploration_(options.exploration),
      q_(mdp.InitialQ()),
      max_steps_(options.max_episode_steps > 0 ? options.max_episode_steps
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
    target += options_.discount * best;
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
  lattice_.Declare(p);
  p.Declare("learning_rate", &learning_rate_, "alpha in (0, 1]", Within(1e-12, 1.0));
  p.Declare(
      "replay_sweeps", &replay_sweeps_,
      "backward replays of each episode's transitions at its end (0 = plain online Q-learning)",
      [](int v) { return v >= 0 && v <= 100 ? "" : "must be in [0, 100]"; });
  p.Declare("save", &save_, "save the trained Q-table to this file (planbench plan --save)");
  p.Declare("policy", &policy_, "load the Q-table from this file instead of training (--policy)");
}

geometry::Capabilities QLearningMethod::capabilities() const {
  geometry::Capabilities c;
  c.learns = true;
  return c;
}

LatticeMdpOptions QLearningMethod::MdpOptions() const { return lattice_.MdpOptions(name()); }

QLearningOptions QLearningMethod::LearnerOptions() const {
  QLearningOptions o;
  o.learning_rate = learning_rate_;
  o.discount = lattice_.discount;
  o.exploration = lattice_.Exploration();
  o.max_episode_steps = lattice_.max_episode_steps;
  o.replay_sweeps = replay_sweeps_;
  o.convergence = lattice_.Convergence();
  const std::string bad = o.Validate();
  if (!bad.empty()) throw geometry::ConfigError("q-learning", 0, bad);
  return o;
}

geometry::MethodResult QLearningMethod::Solve(const geometry::Problem& problem,
                                              const geometry::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  geometry::MethodResult result;
  const LatticeMdpOptions mdp_options = MdpOptions();
  const QLearningOptions learner_options = LearnerOptions();
  const LatticeMdp mdp(problem, mdp_options);
  const maps::Lattice& lattice = mdp.lattice();
  result.extra["states"] = mdp.num_valid_states();
  result.extra["actions"] = mdp.num_actions();
  if (const auto refusal = CheckLatticeProblem(problem, mdp)) {
    result.status = refusal->status;
    AppendNote(refusal->note, &result);
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  QLearner agent(mdp, learner_options, seed);
  const QTableShape shape{lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(),
                          lattice.step()};
  result.extra["setup_s"] = SecondsSince(t0);
  result.extra["max_episode_steps"] = static_cast<double>(agent.max_episode_steps());

  bool converged = false;
  if (!policy_.empty()) {
    QTableFile file = LoadQTable(policy_, shape);
    agent.q() = std::move(file.values);
    result.note = "policy loaded from " + policy_ + ", no training";
    if (file.scene != problem.scene_name) {
      result.note += " (trained on scene '" + file.scene + "')";
    }
  } else {
    converged = TrainUntilConverged(agent, mdp, learner_options.convergence, budget, t0, &result);
  }

  const Rollout& rollout = agent.GreedyRollout();
  AttachGreedyPath(problem, mdp, rollout, &result);

  if (!save_.empty()) {
    QTableFile file;
    file.method = name();
    file.scene = problem.scene_name;
    file.shape = shape;
    file.settings = params().Values();
    file.settings.erase("save");
    file.settings.erase("policy");
    file.values = agent.q();
    SaveQTable(save_, file);
  }

  if (policy_.empty()) {
    FinishTrainedResult(converged, rollout, t0, &result);
    return result;
  }
  result.status = rollout.reached_goal ? geometry::Status::kExact : geometry::Status::kApproximate;
  if (!rollout.reached_goal) {
    AppendNote(std::string("the loaded policy's greedy rollout does not reach the goal (it ") +
                   (rollout.collided ? "collides"
                    : rollout.looped ? "loops"
                                     : "stops") +
                   " after " + std::to_string(rollout.states.size() - 1) + " moves)",
               &result);
  }
  result.planning_time_s = SecondsSince(t0);
  return result;
}

geometry::MethodInfo QLearningInfo() {
  return {"q-learning",
          "tabular Q-learning on the lattice MDP (epsilon-greedy / Boltzmann, potential field), "
          "Table 1 conditions by actions/step/headings/potential_field",
          [] { return std::unique_ptr<geometry::Method>(new QLearningMethod()); }};
}

}  // namespace planbench::learners
