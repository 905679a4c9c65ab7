#include "learners/a3c/a3c_method.h"

#include <memory>
#include <optional>
#include <vector>

#include "learners/common/lattice_driver.h"
#include "learners/common/q_network_file.h"
#include "method/errors.h"

namespace planbench::learners {

A3cMethodOptions A3cDefaults() {
  A3cMethodOptions o;
  o.lattice = NetworkLearnerPreset(Condition::kM4);
  return o;
}

A3cMethod::A3cMethod() : options_(A3cDefaults()) {
  auto& p = params();
  // a3c explores by sampling its own policy (entropy_beta) and has no Q-values to seed: the
  // exploration parameters, q_init and field_init_gain are not its.
  options_.lattice.Declare(p, {/*exploration=*/false, /*q_values=*/false});
  A3cOptions& a = options_.agent;
  DeclareHiddenLayers(p, &a.hidden,
                      "hidden layer widths of the actor and of the critic, comma-separated (tanh)");
  p.Declare("learning_rate", &a.learning_rate, "the actor's learning rate (RMSProp or Adam)",
            Above(0.0));
  p.Declare("critic_learning_rate", &a.critic_learning_rate,
            "the critic's learning rate (RMSProp or Adam)", Above(0.0));
  p.Declare("n_steps", &a.n_steps,
            "moves per update: the n of the n-step returns (t_max); a segment runs on across "
            "episode ends, the return cut at each",
            IntWithin(1, 1000));
  using Kind = SharedOptimizerOptions::Kind;
  p.DeclareChoice<Kind>("optimizer", &a.optimizer,
                        "the workers' shared optimiser: adam (two moments) or rmsprop (Mnih et "
                        "al.'s shared RMSProp, one moment; on P1 it took more episodes)",
                        {{"adam", Kind::kAdam}, {"rmsprop", Kind::kRmsProp}});
  p.Declare("rmsprop_decay", &a.rmsprop_decay,
            "RMSProp's alpha: g <- alpha g + (1 - alpha) dtheta^2", WithinOpen(0.0, 1.0));
  p.Declare("rmsprop_epsilon", &a.rmsprop_epsilon,
            "RMSProp's epsilon under the root: theta <- theta - lr dtheta / sqrt(g + epsilon)",
            Above(0.0));
  p.Declare("lock_free", &a.lock_free,
            "Hogwild: the workers step the shared networks with relaxed atomics and no lock "
            "(off: a mutex a stripe of 2048 parameters)");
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
  if (options_.lattice.mdp.field_use.init) {
    return "a3c has no Q-values to seed: potential_field init (or on = reward+init) does not "
           "apply to it (use potential_field=reward or shaping)";
  }
  if (!options_.save.empty() && !options_.policy.empty()) {
    return "save and policy together: a loaded network is not trained, so there is nothing new "
           "to save";
  }
  return CheckPolicyParameter(options_.policy, ReadQNetworkHeader, name());
}

std::string A3cMethod::CheckProblem(const geometry::Problem& problem) const {
  return CheckPolicyShape(options_.policy, ReadQNetworkHeader, problem, options_.lattice.mdp);
}

namespace {

/// One Solve of a3c: the agent and its network file (actor and critic).
class A3cParts : public NetworkSolveParts {
 public:
  A3cParts(const geometry::Problem& problem, const A3cMethodOptions& options,
           const std::string& method, uint64_t seed)
      : NetworkSolveParts(method), problem_(problem), options_(options), seed_(seed) {}
  LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point /*t0*/,
                          method::MethodResult* /*result*/) override {
    A3cAgent& agent = a3c_.emplace(problem_, mdp, options_.lattice.episodes, options_.agent, seed_);
    file_.Bind({agent.NetworkShapes(), agent.features().names(),
                [&agent](const std::vector<float>& theta) { agent.LoadParameters(theta); },
                [&agent] { return agent.Parameters(); }});
    return agent_ = &agent;
  }
  void RecordSetup(Clock::time_point /*t0*/, method::MethodResult* result) override {
    result->extra["features"] = a3c_->features().size();
    result->extra["network_parameters"] = static_cast<double>(a3c_->Parameters().size());
    result->extra["workers"] = options_.agent.workers;
  }
  bool BeforeTraining(const method::Budget& /*budget*/, Clock::time_point t0,
                      method::MethodResult* result) override {
    result->extra["setup_s"] = SecondsSince(t0);
    return true;
  }
  void AfterTraining(method::MethodResult* result) override {
    result->extra["env_steps"] = static_cast<double>(a3c_->env_steps());
    result->extra["updates"] = static_cast<double>(a3c_->updates());
  }

 private:
  const geometry::Problem& problem_;
  const A3cMethodOptions& options_;
  uint64_t seed_;
  std::optional<A3cAgent> a3c_;
};

}  // namespace

method::MethodResult A3cMethod::Solve(const geometry::Problem& problem,
                                      const method::Budget& budget, uint64_t seed) {
  A3cParts parts(problem, options_, name(), seed);
  return SolveOnLattice(problem, budget, SolveConfig(options_, params()), parts);
}

namespace {

std::unique_ptr<method::Method> MakeA3c() { return std::make_unique<A3cMethod>(); }

}  // namespace

method::MethodInfo A3cInfo() {
  return {"a3c",
          "asynchronous advantage actor-critic (Eq. 26): softmax actor and critic MLPs, n-step "
          "returns, entropy bonus, `workers` threads on shared RMSProp or Adam; lattice MDP "
          "parameters as "
          "q-learning's (default M4 as dqn)",
          MakeA3c, kDeepLearnerTimeLimitS};
}

}  // namespace planbench::learners
