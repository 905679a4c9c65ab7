#include "learners/a3c/a3c_method.h"

#include <memory>

#include "learners/dqn/q_network_file.h"
#include "method/errors.h"

namespace planbench::learners {

A3cMethodOptions A3cDefaults() {
  A3cMethodOptions o;
  LatticeMdpOptions& mdp = o.lattice.mdp;
  mdp.actions = 4;
  mdp.step = 3;
  mdp.headings = 8;
  mdp.discount = 0.95;
  mdp.reward.collision_penalty = 30.0;
  o.lattice.episodes.max_episode_steps = 200;
  return o;
}

A3cMethod::A3cMethod() : options_(A3cDefaults()) {
  auto& p = params();
  options_.lattice.Declare(p);
  A3cOptions& a = options_.agent;
  DeclareHiddenLayers(p, &a.hidden,
                      "hidden layer widths of the actor and of the critic, comma-separated (tanh)");
  p.Declare("learning_rate", &a.learning_rate, "the actor's Adam learning rate", Above(0.0));
  p.Declare("critic_learning_rate", &a.critic_learning_rate, "the critic's Adam learning rate",
            Above(0.0));
  p.Declare("n_steps", &a.n_steps, "moves per update: the n of the n-step returns (t_max)",
            IntWithin(1, 1000));
  p.Declare("entropy_beta", &a.entropy_beta,
            "beta of Eq. 26: weight of the policy's entropy bonus beta H(pi)", AtLeast(0.0));
  p.Declare("workers", &a.workers, "worker threads, each with its own episodes and random stream",
            IntWithin(1, 64));
  p.Declare("max_grad_norm", &a.max_grad_norm,
            "clip each network's gradient norm to this per update (0 = off)", AtLeast(0.0));
  p.Declare("exploration_bonus", &a.exploration_bonus,
            "count-based bonus: learn from r + exploration_bonus / sqrt(N(s')), N the visits of "
            "the next state by all workers (A3C+, Bellemare et al. 2016; 0 = plain A3C)",
            AtLeast(0.0));
  p.Declare("save", &options_.save, "save the trained actor and critic to this file (--save)");
  p.Declare("policy", &options_.policy,
            "load the actor and critic from this file instead of training (--policy)");
}

method::Capabilities A3cMethod::capabilities() const {
  method::Capabilities c;
  c.learns = true;
  return c;
}

std::string A3cMethod::Validate() const {
  std::string bad = options_.lattice.Validate();
  if (bad.empty()) bad = options_.agent.Validate();
  if (!bad.empty()) return bad;
  const ExplorationOptions& e = options_.lattice.episodes.exploration;
  if (e.kind != ExplorationOptions::Kind::kEpsilonGreedy || e.epsilon.start != 0.0 ||
      e.epsilon.end != 0.0) {
    return "a3c explores by sampling its own policy (entropy_beta): exploration=boltzmann and "
           "epsilon_start/epsilon_end other than 0 do not apply to it";
  }
  const LatticeMdpOptions& mdp = options_.lattice.mdp;
  if (mdp.field_use.init || mdp.q_init != 0.0) {
    return "a3c has no Q-values to seed: potential_field init (or on = reward+init) and q_init "
           "do not apply to it (use potential_field=reward or shaping)";
  }
  if (!options_.save.empty() && !options_.policy.empty()) {
    return "save and policy together: a loaded network is not trained, so there is nothing new "
           "to save";
  }
  return CheckPolicyParameter(options_.policy, ReadQNetworkHeader, name());
}

method::MethodResult A3cMethod::Solve(const geometry::Problem& problem,
                                      const method::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  method::MethodResult result;
  const LatticeLearnerOptions& lattice_options = options_.lattice;
  if (RefuseSetupOverBudget(problem, lattice_options.mdp, budget, t0, &result)) return result;
  const LatticeMdp mdp(problem, lattice_options.mdp);
  if (OutOfTime("while the lattice MDP was built", budget, t0, &result)) return result;
  if (RefuseUnlearnable(problem, mdp, t0, &result)) return result;
  A3cAgent agent(problem, mdp, lattice_options.episodes, options_.agent, seed);
  if (OutOfTime("while the state features and networks were made", budget, t0, &result)) {
    return result;
  }
  result.extra["features"] = agent.features().size();
  result.extra["network_parameters"] = static_cast<double>(agent.Parameters().size());
  result.extra["max_episode_steps"] = static_cast<double>(agent.max_episode_steps());
  result.extra["workers"] = options_.agent.workers;
  const maps::Lattice& lattice = mdp.lattice();
  QNetworkFile file;
  file.method = name();
  file.scene = problem.scene_name;
  file.shape = {lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(), lattice.step()};
  file.network = agent.NetworkShapes();
  for (const std::string& f : agent.features().names()) {
    file.features += (file.features.empty() ? "" : ",") + f;
  }

  if (!options_.policy.empty()) {
    const QNetworkFile loaded = LoadQNetwork(options_.policy, file);
    agent.LoadParameters(loaded.parameters);
    NoteLoadedPolicy(options_.policy, loaded.scene, problem, &result);
    const Rollout& rollout = agent.GreedyRollout();
    AttachGreedyPath(problem, mdp, rollout, &result);
    FinishLoadedResult(rollout, t0, &result);
    return result;
  }
  result.extra["setup_s"] = SecondsSince(t0);

  TrainingLog log(mdp, lattice_options.convergence, budget, t0);
  agent.Train(&log);
  // final_exploration: the policy's mean entropy (nats) along the last greedy rollout.
  log.Finish(agent.greedy_entropy(), &result);
  result.extra["env_steps"] = static_cast<double>(agent.env_steps());
  result.extra["updates"] = static_cast<double>(agent.updates());

  const Rollout& rollout = agent.GreedyRollout();
  AttachGreedyPath(problem, mdp, rollout, &result);
  if (!options_.save.empty()) {
    file.settings = PolicySettings(params().Values());
    file.parameters = agent.Parameters();
    SaveQNetwork(options_.save, file);
  }
  FinishTrainedResult(log.converged(), rollout, t0, &result);
  return result;
}

namespace {

std::unique_ptr<method::Method> MakeA3c() { return std::make_unique<A3cMethod>(); }

}  // namespace

method::MethodInfo A3cInfo() {
  return {"a3c",
          "asynchronous advantage actor-critic (Eq. 26): softmax actor and critic MLPs, n-step "
          "returns, entropy bonus, `workers` threads on shared Adam; lattice MDP parameters as "
          "q-learning's (default M4 as dqn)",
          MakeA3c, kDeepLearnerTimeLimitS};
}

}  // namespace planbench::learners
