#include "learners/dqn/dqn_method.h"

#include "geometry/errors.h"
#include "learners/dqn/q_network_file.h"

namespace planbench::learners {

DqnMethod::DqnMethod(DqnVariant variant) : variant_(variant) {
  // The shared lattice parameters, with this family's defaults (learners/README.md says why):
  // the M4 conditions for dqn and ddqn, M6 (M4 plus the field) for pdqn; gamma 0.95 and a
  // collision penalty of 30 (twice the discounted cost of wandering for ever, as q-learning's
  // 200 is at gamma 0.99), which keeps the values in a range a small network fits; a little
  // epsilon at first on top of the optimism; episodes cut at 200 moves.
  lattice_.actions = 4;
  lattice_.step = 3;
  lattice_.headings = 8;
  lattice_.potential_field = variant == DqnVariant::kPdqn ? "on" : "off";
  lattice_.discount = 0.95;
  lattice_.collision_penalty = 30.0;
  lattice_.epsilon_start = 0.1;
  lattice_.epsilon_end = 0.0;
  lattice_.epsilon_decay = 100.0;
  lattice_.max_episode_steps = 200;
  double_q_ = variant == DqnVariant::kDdqn;

  auto& p = params();
  lattice_.Declare(p);
  p.Declare("hidden", &hidden_, "hidden layer widths of the Q-network, comma-separated (tanh)");
  p.Declare("optimizer", &optimizer_,
            "adam | sgd (gradient descent with momentum; adaptive_lr = the paper's traingdx)",
            {"adam", "sgd"});
  p.Declare("learning_rate", &learning_rate_, "the optimiser's learning rate", AtLeast(1e-12));
  p.Declare("momentum", &momentum_, "sgd: momentum in [0, 1)", Within(0.0, 0.999999));
  p.Declare("adaptive_lr", &adaptive_lr_,
            "sgd: traingdx's adaptive rate (x1.05 when the loss falls, x0.7 when it rises >4%)");
  p.Declare("loss", &loss_, "huber | mse (e^2/2) on the TD error", {"huber", "mse"});
  p.Declare("huber_delta", &huber_delta_, "Huber threshold", AtLeast(1e-12));
  p.Declare("batch_size", &batch_size_, "transitions per gradient step",
            [](int v) { return v >= 1 && v <= 4096 ? "" : "must be in [1, 4096]"; });
  p.Declare("buffer_size", &buffer_size_, "replay buffer capacity (transitions)",
            [](int v) { return v >= 1 ? "" : "must be >= 1"; });
  p.Declare("distinct_replay", &distinct_replay_,
            "store each (state, action) once in the replay buffer (the MDP is deterministic)");
  p.Declare("warmup_steps", &warmup_steps_, "environment steps before the first update",
            [](int v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare("updates_per_step", &updates_per_step_,
            "gradient steps per environment step (0.25 = one every 4 moves)", Within(1e-6, 64.0));
  p.Declare("target_update", &target_update_,
            "target network: hard copy every N gradient steps (0 = Polyak averaging, target_tau)",
            [](int v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare("target_tau", &target_tau_,
            "Polyak rate: theta_target <- tau theta + (1 - tau) theta_target per gradient step",
            Within(1e-9, 1.0));
  p.Declare("max_grad_norm", &max_grad_norm_, "clip the gradient's norm to this (0 = off)",
            AtLeast(0.0));
  p.Declare("optimism_visits", &optimism_visits_,
            "R-max-style optimism: a pair (s, a) tried fewer than this many times is worth its "
            "initial value Q0 (q_init, or the field's with potential_field init) when acting and "
            "in the bootstrap (0 = off: epsilon-greedy alone)",
            [](int v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare("optimism_margin", &optimism_margin_,
            "> 0: an unknown pair is worth min(Q0, the network's estimate + this), so that what "
            "the network generalised spares trying every colliding move (0 = off: Q0 alone)",
            AtLeast(0.0));
  p.Declare("greedy_tolerance", &greedy_tolerance_,
            "greedy rollouts take the lowest-index action within this of the best value",
            AtLeast(0.0));
  p.Declare("eval_tau", &eval_tau_,
            "greedy rollouts use a Polyak average of the online weights at this rate per "
            "update (0 = the online network)",
            Within(0.0, 1.0));
  p.Declare("greedy_optimism", &greedy_optimism_,
            "greedy rollouts value an untried pair as training does (Q0), as q-learning's table");
  p.Declare("double_q", &double_q_,
            "Double DQN target (Eq. 27): the online network picks a', the target evaluates it");
  p.Declare("feature_position", &feature_position_, "state features: x, y scaled to [-1, 1]");
  p.Declare("feature_heading", &feature_heading_, "state features: heading one-hot (headings=8)");
  p.Declare("feature_rays", &feature_rays_,
            "state features: free moves along 8 directions from the heading, over ray_length");
  p.Declare("feature_clearance", &feature_clearance_,
            "state features: World::Clearance over 4 lattice units, clipped to 1");
  p.Declare("ray_length", &ray_length_, "moves a ray looks ahead",
            [](int v) { return v >= 1 && v <= 40 ? "" : "must be in [1, 40]"; });
  p.Declare("pretrain_epochs", &pretrain_epochs_,
            "with potential_field init: full-batch epochs fitting the network to the "
            "field-seeded Q0 before training (the paper's BPNN, up to 1000)",
            [](int v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare("pretrain_goal", &pretrain_goal_, "pre-training stops below this mean squared error",
            AtLeast(0.0));
  p.Declare("save", &save_, "save the trained network to this file (planbench plan --save)");
  p.Declare("policy", &policy_, "load the network from this file instead of training (--policy)");
}

std::string DqnMethod::name() const {
  switch (variant_) {
    case DqnVariant::kDqn:
      return "dqn";
    case DqnVariant::kDdqn:
      return "ddqn";
    case DqnVariant::kPdqn:
      return "pdqn";
  }
  return "dqn";
}

geometry::Capabilities DqnMethod::capabilities() const {
  geometry::Capabilities c;
  c.learns = true;
  return c;
}

LatticeMdpOptions DqnMethod::MdpOptions() const { return lattice_.MdpOptions(name()); }

DqnOptions DqnMethod::AgentOptions() const {
  DqnOptions o;
  if (!nn::ParseLayers(hidden_, &o.hidden)) {
    throw geometry::ConfigError(
        name(), 0, "hidden must be comma-separated positive widths, got '" + hidden_ + "'");
  }
  o.optimizer.kind =
      optimizer_ == "sgd" ? nn::OptimizerOptions::Kind::kSgd : nn::OptimizerOptions::Kind::kAdam;
  o.optimizer.learning_rate = learning_rate_;
  o.optimizer.momentum = momentum_;
  o.optimizer.adaptive_lr = adaptive_lr_;
  o.loss.kind = loss_ == "mse" ? nn::LossOptions::Kind::kMse : nn::LossOptions::Kind::kHuber;
  o.loss.delta = huber_delta_;
  o.discount = lattice_.discount;
  o.double_q = double_q_;
  o.batch_size = batch_size_;
  o.buffer_size = buffer_size_;
  o.warmup_steps = warmup_steps_;
  o.distinct_replay = distinct_replay_;
  o.updates_per_step = updates_per_step_;
  o.target_update = target_update_;
  o.target_tau = target_tau_;
  o.max_grad_norm = max_grad_norm_;
  o.optimism_visits = optimism_visits_;
  o.optimism_margin = optimism_margin_;
  o.greedy_tolerance = greedy_tolerance_;
  o.eval_tau = eval_tau_;
  o.greedy_optimism = greedy_optimism_;
  o.exploration = lattice_.Exploration();
  o.max_episode_steps = lattice_.max_episode_steps;
  o.features.position = feature_position_;
  o.features.heading = feature_heading_;
  o.features.rays = feature_rays_;
  o.features.clearance = feature_clearance_;
  o.features.ray_length = ray_length_;
  o.pretrain_epochs = pretrain_epochs_;
  o.pretrain_goal = pretrain_goal_;
  o.convergence = lattice_.Convergence();
  const std::string bad = o.Validate();
  if (!bad.empty()) throw geometry::ConfigError(name(), 0, bad);
  return o;
}

geometry::MethodResult DqnMethod::Solve(const geometry::Problem& problem,
                                        const geometry::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  geometry::MethodResult result;
  const LatticeMdpOptions mdp_options = MdpOptions();
  DqnOptions agent_options = AgentOptions();
  const LatticeMdp mdp(problem, mdp_options);
  result.extra["states"] = mdp.num_valid_states();
  result.extra["actions"] = mdp.num_actions();
  if (const auto refusal = CheckLatticeProblem(problem, mdp)) {
    result.status = refusal->status;
    AppendNote(refusal->note, &result);
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  DqnAgent agent(problem, mdp, agent_options, seed);
  result.extra["features"] = agent.features().size();
  result.extra["network_parameters"] = static_cast<double>(agent.online().parameters().size());
  result.extra["max_episode_steps"] = static_cast<double>(agent.max_episode_steps());
  const maps::Lattice& lattice = mdp.lattice();
  QNetworkFile file;
  file.method = name();
  file.scene = problem.scene_name;
  file.shape = {lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(), lattice.step()};
  file.network = agent.online().shape().ToString();
  for (const std::string& f : agent.features().names()) {
    file.features += (file.features.empty() ? "" : ",") + f;
  }

  if (!policy_.empty()) {
    const QNetworkFile loaded = LoadQNetwork(policy_, file);
    agent.LoadParameters(Eigen::Map<const nn::VectorT<float>>(
        loaded.parameters.data(), static_cast<Eigen::Index>(loaded.parameters.size())));
    result.note = "policy loaded from " + policy_ + ", no training";
    if (loaded.scene != problem.scene_name) {
      result.note += " (trained on scene '" + loaded.scene + "')";
    }
    const Rollout& rollout = agent.GreedyRollout();
    AttachGreedyPath(problem, mdp, rollout, &result);
    result.status =
        rollout.reached_goal ? geometry::Status::kExact : geometry::Status::kApproximate;
    if (!rollout.reached_goal) {
      AppendNote("the loaded policy's greedy rollout does not reach the goal", &result);
    }
    result.planning_time_s = SecondsSince(t0);
    return result;
  }

  // The initial Q-values are the potential field's (or a constant q_init): the network is
  // fitted to them before training, as q-learning's table starts from them (the optimism rule
  // uses them either way).
  if ((mdp_options.field_use.init || mdp_options.q_init != 0.0) && pretrain_epochs_ > 0) {
    result.extra["pretrain_mse"] = agent.Pretrain(pretrain_epochs_, pretrain_goal_);
  }
  result.extra["setup_s"] = SecondsSince(t0);

  const bool converged =
      TrainUntilConverged(agent, mdp, agent_options.convergence, budget, t0, &result);
  result.extra["env_steps"] = static_cast<double>(agent.env_steps());
  result.extra["gradient_steps"] = static_cast<double>(agent.gradient_steps());
  result.extra["recent_loss"] = agent.recent_loss();

  const Rollout& rollout = agent.GreedyRollout();
  AttachGreedyPath(problem, mdp, rollout, &result);
  if (!save_.empty()) {
    file.settings = params().Values();
    file.settings.erase("save");
    file.settings.erase("policy");
    const auto& theta = agent.greedy_network().parameters();
    file.parameters.assign(theta.data(), theta.data() + theta.size());
    SaveQNetwork(save_, file);
  }
  FinishTrainedResult(converged, rollout, t0, &result);
  return result;
}

namespace {

std::unique_ptr<geometry::Method> MakeDqn() {
  return std::make_unique<DqnMethod>(DqnVariant::kDqn);
}
std::unique_ptr<geometry::Method> MakeDdqn() {
  return std::make_unique<DqnMethod>(DqnVariant::kDdqn);
}
std::unique_ptr<geometry::Method> MakePdqn() {
  return std::make_unique<DqnMethod>(DqnVariant::kPdqn);
}

}  // namespace

geometry::MethodInfo DqnInfo() {
  return {"dqn",
          "deep Q-network (Eq. 23): MLP on lattice-state features, replay, target network, "
          "epsilon-greedy; lattice MDP parameters as q-learning's (default M4: step 3, 8 headings)",
          MakeDqn};
}

geometry::MethodInfo DdqnInfo() {
  return {"ddqn",
          "double DQN (Eq. 27): dqn with the online network choosing and the target evaluating "
          "a' (double_q=true)",
          MakeDdqn};
}

geometry::MethodInfo PdqnInfo() {
  return {"pdqn",
          "DQN with the potential field (Eq. 24-25): its reward term, its seeded Q-values for "
          "untried moves and as the network's pre-training (potential_field=on; default M6)",
          MakePdqn};
}

}  // namespace planbench::learners
