#include "learners/dqn/dqn_method.h"

#include <optional>
#include <vector>

#include "learners/common/lattice_driver.h"
#include "learners/common/q_network_file.h"
#include "method/errors.h"

namespace planbench::learners {

DqnMethodOptions DqnDefaults(DqnVariant variant) {
  DqnMethodOptions o;
  o.lattice = NetworkLearnerPreset(variant == DqnVariant::kPdqn ? Condition::kM6 : Condition::kM4);
  o.lattice.episodes.exploration.epsilon = {Schedule::Shape::kExponential, 0.1, 0.0, 100.0};
  o.agent.double_q = variant == DqnVariant::kDdqn;
  return o;
}

DqnMethod::DqnMethod(DqnVariant variant) : variant_(variant), options_(DqnDefaults(variant)) {
  auto& p = params();
  options_.lattice.Declare(p);
  DqnOptions& a = options_.agent;
  DeclareHiddenLayers(p, &a.hidden, "hidden layer widths of the Q-network, comma-separated (tanh)");
  p.DeclareChoice<nn::OptimizerOptions::Kind>(
      "optimizer", &a.optimizer.kind,
      "adam | sgd (gradient descent with momentum; adaptive_lr = the paper's traingdx)",
      {{"adam", nn::OptimizerOptions::Kind::kAdam}, {"sgd", nn::OptimizerOptions::Kind::kSgd}});
  p.Declare("learning_rate", &a.optimizer.learning_rate, "the optimiser's learning rate",
            Above(0.0));
  p.Declare("momentum", &a.optimizer.momentum, "sgd: momentum in [0, 1)", WithinOpen(0.0, 1.0));
  p.Declare("adaptive_lr", &a.optimizer.adaptive_lr,
            "sgd: traingdx's adaptive rate (x1.05 when the loss falls, x0.7 when it rises >4%)");
  p.DeclareChoice<nn::LossOptions::Kind>(
      "loss", &a.loss.kind, "huber | mse (e^2/2) on the TD error",
      {{"huber", nn::LossOptions::Kind::kHuber}, {"mse", nn::LossOptions::Kind::kMse}});
  p.Declare("huber_delta", &a.loss.delta, "Huber threshold", Above(0.0));
  p.Declare("batch_size", &a.batch_size, "transitions per gradient step", IntWithin(1, 4096));
  p.Declare("buffer_size", &a.buffer_size, "replay buffer capacity (transitions)", IntAtLeast(1));
  p.Declare("distinct_replay", &a.distinct_replay,
            "store each (state, action) once in the replay buffer (the MDP is deterministic)");
  p.Declare("warmup_steps", &a.warmup_steps, "environment steps before the first update",
            IntAtLeast(0));
  p.Declare("updates_per_step", &a.updates_per_step,
            "gradient steps per environment step (0.25 = one every 4 moves)",
            AboveAtMost(0.0, 64.0));
  p.Declare("target_update", &a.target_update,
            "target network: hard copy every N gradient steps (0 = Polyak averaging, target_tau)",
            IntAtLeast(0));
  p.Declare("target_tau", &a.target_tau,
            "Polyak rate: theta_target <- tau theta + (1 - tau) theta_target per gradient step",
            AboveAtMost(0.0, 1.0));
  p.Declare("max_grad_norm", &a.max_grad_norm, "clip the gradient's norm to this (0 = off)",
            AtLeast(0.0));
  p.Declare("optimism_visits", &a.optimism_visits,
            "R-max-style optimism: a pair (s, a) tried fewer than this many times is worth its "
            "initial value Q0 (q_init, or the field's with potential_field init) when acting and "
            "in the bootstrap (0 = off: epsilon-greedy alone)",
            IntAtLeast(0));
  p.Declare("optimism_margin", &a.optimism_margin,
            "> 0: an unknown pair is worth min(Q0, the network's estimate + this), so that what "
            "the network generalised spares trying every colliding move (0 = off: Q0 alone)",
            AtLeast(0.0));
  p.Declare("greedy_tolerance", &a.greedy_tolerance,
            "greedy rollouts take the lowest-index action within this of the best value",
            AtLeast(0.0));
  p.Declare("eval_tau", &a.eval_tau,
            "greedy rollouts use a Polyak average of the online weights at this rate per "
            "update (0 = the online network)",
            Within(0.0, 1.0));
  p.Declare("greedy_optimism", &a.greedy_optimism,
            "greedy rollouts value an untried pair as training does (Q0), as q-learning's table");
  p.Declare("double_q", &a.double_q,
            "Double DQN target (Eq. 27): the online network picks a', the target evaluates it");
  p.Declare("feature_position", &a.features.position, "state features: x, y scaled to [-1, 1]");
  p.Declare("feature_heading", &a.features.heading, "state features: heading one-hot (headings=8)");
  p.Declare("feature_rays", &a.features.rays,
            "state features: free moves along 8 directions from the heading, over ray_length");
  p.Declare("feature_clearance", &a.features.clearance,
            "state features: World::Clearance over 4 lattice units, clipped to 1");
  p.Declare("ray_length", &a.features.ray_length, "moves a ray looks ahead", IntWithin(1, 40));
  p.Declare("pretrain_epochs", &a.pretrain_epochs,
            "with potential_field init: full-batch epochs fitting the network to the "
            "field-seeded Q0 before training (the paper's BPNN, up to 1000)",
            IntAtLeast(0));
  p.Declare("pretrain_goal", &a.pretrain_goal, "pre-training stops below this mean squared error",
            AtLeast(0.0));
  p.Declare("save", &options_.save,
            "save the trained network to this file (planbench plan --save)");
  p.Declare("policy", &options_.policy,
            "load the network from this file instead of training (--policy)");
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

method::Capabilities DqnMethod::capabilities() const {
  method::Capabilities c;
  c.learns = true;
  return c;
}

std::string DqnMethod::Validate() const {
  std::string bad = options_.lattice.Validate();
  if (bad.empty()) bad = options_.agent.Validate();
  if (!bad.empty()) return bad;
  const DqnOptions& a = options_.agent;
  const int headings = options_.lattice.mdp.headings;
  if (FeatureNames(a.features, headings).empty()) {
    return "the state features are empty: feature_heading alone adds nothing with headings=" +
           std::to_string(headings) +
           " (switch on feature_position, feature_rays or feature_clearance)";
  }
  if (a.optimizer.adaptive_lr && a.optimizer.kind != nn::OptimizerOptions::Kind::kSgd) {
    return "adaptive_lr=on applies to optimizer=sgd only (Adam adapts its own steps)";
  }
  if (a.optimism_margin > 0 && a.optimism_visits == 0) {
    return "optimism_margin caps the optimism of unknown pairs, but optimism_visits is 0 (off)";
  }
  if (!options_.save.empty() && !options_.policy.empty()) {
    return "save and policy together: a loaded network is not trained, so there is nothing new "
           "to save";
  }
  return CheckPolicyParameter(options_.policy, ReadQNetworkHeader, name());
}

namespace {

/// One Solve of a deep Q-learner: the agent, its network file and its pre-training.
class DqnParts : public NetworkSolveParts {
 public:
  DqnParts(const geometry::Problem& problem, const DqnMethodOptions& options,
           const std::string& method, uint64_t seed)
      : NetworkSolveParts(method), problem_(problem), options_(options), seed_(seed) {}
  LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point /*t0*/,
                          method::MethodResult* /*result*/) override {
    DqnAgent& agent = dqn_.emplace(problem_, mdp, options_.lattice.episodes, options_.agent, seed_);
    file_.Bind({agent.online().shape().ToString(), agent.features().names(),
                [&agent](const std::vector<float>& theta) {
                  agent.LoadParameters(Eigen::Map<const nn::VectorT<float>>(
                      theta.data(), static_cast<Eigen::Index>(theta.size())));
                },
                [&agent] {
                  const auto& theta = agent.greedy_network().parameters();
                  return std::vector<float>(theta.data(), theta.data() + theta.size());
                }});
    return agent_ = &agent;
  }
  void RecordSetup(Clock::time_point /*t0*/, method::MethodResult* result) override {
    result->extra["features"] = dqn_->features().size();
    result->extra["network_parameters"] = static_cast<double>(dqn_->online().parameters().size());
  }
  bool BeforeTraining(const method::Budget& budget, Clock::time_point t0,
                      method::MethodResult* result) override {
    // The initial Q-values are the potential field's (or a constant q_init): the network is
    // fitted to them before training, as q-learning's table starts from them (the optimism rule
    // uses them either way).
    const LatticeMdpOptions& mdp_options = options_.lattice.mdp;
    const DqnOptions& agent_options = options_.agent;
    if ((mdp_options.field_use.init || mdp_options.q_init != 0.0) &&
        agent_options.pretrain_epochs > 0) {
      result->extra["pretrain_mse"] =
          dqn_->Pretrain(agent_options.pretrain_epochs, agent_options.pretrain_goal,
                         DeadlineAfter(t0, budget.time_limit_s));
      if (OutOfTime("during pre-training", budget, t0, result)) return false;
    }
    result->extra["setup_s"] = SecondsSince(t0);
    return true;
  }
  void AfterTraining(method::MethodResult* result) override {
    result->extra["env_steps"] = static_cast<double>(dqn_->env_steps());
    result->extra["gradient_steps"] = static_cast<double>(dqn_->gradient_steps());
    result->extra["recent_loss"] = dqn_->recent_loss();
  }

 private:
  const geometry::Problem& problem_;
  const DqnMethodOptions& options_;
  uint64_t seed_;
  std::optional<DqnAgent> dqn_;
};

}  // namespace

std::string DqnMethod::CheckProblem(const geometry::Problem& problem) const {
  return CheckPolicyShape(options_.policy, ReadQNetworkHeader, problem, options_.lattice.mdp);
}

method::MethodResult DqnMethod::Solve(const geometry::Problem& problem,
                                      const method::Budget& budget, uint64_t seed) {
  DqnParts parts(problem, options_, name(), seed);
  return SolveOnLattice(problem, budget, SolveConfig(options_, params()), parts);
}

namespace {

std::unique_ptr<method::Method> MakeDqn() { return std::make_unique<DqnMethod>(DqnVariant::kDqn); }
std::unique_ptr<method::Method> MakeDdqn() {
  return std::make_unique<DqnMethod>(DqnVariant::kDdqn);
}
std::unique_ptr<method::Method> MakePdqn() {
  return std::make_unique<DqnMethod>(DqnVariant::kPdqn);
}

}  // namespace

method::MethodInfo DqnInfo() {
  return {"dqn",
          "deep Q-network (Eq. 23): MLP on lattice-state features, replay, target network, "
          "epsilon-greedy; lattice MDP parameters as q-learning's (default M4: step 3, 8 headings)",
          MakeDqn, kDeepLearnerTimeLimitS};
}

method::MethodInfo DdqnInfo() {
  return {"ddqn",
          "double DQN (Eq. 27): dqn with the online network choosing and the target evaluating "
          "a' (double_q=true)",
          MakeDdqn, kDeepLearnerTimeLimitS};
}

method::MethodInfo PdqnInfo() {
  return {"pdqn",
          "DQN with the potential field (Eq. 24-25): its reward term, its seeded Q-values for "
          "untried moves and as the network's pre-training (potential_field=on; default M6)",
          MakePdqn, kDeepLearnerTimeLimitS};
}

}  // namespace planbench::learners
