#include "learners/ddpg/ddpg_method.h"

#include <chrono>

#include "geometry/world.h"
#include "learners/common/continuous_log.h"
#include "learners/common/convergence_params.h"
#include "learners/common/lattice_learning.h"
#include "method/errors.h"

namespace planbench::learners {

/// ddpg's time limit when a budget gives none (MethodInfo::default_time_limit_s): it trains for
/// 5-35 s on P1-P3 (learners/README.md, "Measured").
constexpr double kDdpgTimeLimitS = 30.0;

using method::AtLeast;
using method::Within;

DdpgMethod::DdpgMethod() {
  auto& p = params();
  DdpgOptions& o = options_;
  o.env.Declare(p);
  p.DeclareText(
      "hidden", "hidden layer widths of actor and critics, comma-separated (tanh)",
      [&o](const std::string& text) -> std::string {
        std::vector<int> layers;
        if (!nn::ParseLayers(text, &layers)) return "expects comma-separated positive widths";
        if (const std::string bad = nn::MlpShape{1, layers, 1}.Validate(); !bad.empty()) {
          return bad;
        }
        o.hidden = layers;
        return "";
      },
      [&o] {
        std::string s;
        for (int h : o.hidden) s += (s.empty() ? "" : ",") + std::to_string(h);
        return s;
      });
  p.Declare("actor_learning_rate", &o.actor_learning_rate, "Adam's rate for the actor",
            method::Above(0.0));
  p.Declare("critic_learning_rate", &o.critic_learning_rate, "Adam's rate for the critic(s)",
            method::Above(0.0));
  p.Declare("batch_size", &o.batch_size, "transitions per gradient step",
            method::IntWithin(1, 4096));
  p.Declare("buffer_size", &o.buffer_size, "replay ring capacity (transitions)",
            method::LongWithin(1, 10000000));
  p.Declare("warmup_steps", &o.warmup_steps,
            "environment steps of uniform random actions before the first update",
            method::LongAtLeast(0));
  p.Declare("updates_per_step", &o.updates_per_step,
            "gradient steps per environment step (0.5 = one every two)", Within(0.0, 64.0));
  p.Declare("target_tau", &o.target_tau,
            "Polyak rate of the target networks: theta' <- tau theta + (1 - tau) theta'",
            Within(1e-9, 1.0));
  p.Declare("twin_critics", &o.twin_critics,
            "TD3: two critics, the target takes the smaller value (clipped double Q)");
  p.Declare("target_smoothing", &o.target_smoothing,
            "TD3: target-policy smoothing, clipped Gaussian noise on the target action");
  p.Declare("target_noise", &o.target_noise, "its standard deviation (actions in [-1, 1])",
            AtLeast(0.0));
  p.Declare("target_noise_clip", &o.target_noise_clip, "its clip", AtLeast(0.0));
  p.Declare("policy_delay", &o.policy_delay,
            "TD3: actor and targets updated every N critic updates (1 = DDPG)",
            method::IntWithin(1, 100));
  p.Declare("max_grad_norm", &o.max_grad_norm, "clip each network's gradient norm (0 = off)",
            AtLeast(0.0));
  p.DeclareChoice("noise", &o.noise,
                  "exploration noise on the actor's action: gaussian | ou (Ornstein-Uhlenbeck, "
                  "Lillicrap et al.)",
                  {{"gaussian", NoiseKind::kGaussian}, {"ou", NoiseKind::kOrnsteinUhlenbeck}});
  p.DeclareChoice("noise_schedule", &o.noise_sigma.shape,
                  "schedule of the noise's sigma over environment steps after the warm-up: "
                  "constant | linear | exponential (time constant noise_decay steps)",
                  {{"constant", Schedule::Shape::kConstant},
                   {"linear", Schedule::Shape::kLinear},
                   {"exponential", Schedule::Shape::kExponential}});
  p.Declare("noise_start", &o.noise_sigma.start, "sigma at the first episode", AtLeast(0.0));
  p.Declare("noise_end", &o.noise_sigma.end, "sigma's limit", AtLeast(0.0));
  p.Declare("noise_decay", &o.noise_sigma.episodes, "environment steps of sigma's schedule",
            method::Above(0.0));
  p.Declare("ou_theta", &o.ou_theta, "Ornstein-Uhlenbeck mean reversion per step",
            Within(1e-6, 1.0));
  p.Declare("eval_target_actor", &o.eval_target_actor,
            "evaluation rollouts (convergence rule, returned path) drive the target actor, a "
            "Polyak average of the online one (off: the online actor)");
  DeclareTrajectoryConvergence(p, &o.convergence);
  p.Declare("save", &o.save, "save actor and critics to this file (planbench plan --save)");
  p.Declare("policy", &o.policy, "drive the actor of this file without training (--policy)");
}

method::Capabilities DdpgMethod::capabilities() const {
  method::Capabilities c;
  c.kinematic = true;
  c.learns = true;
  c.transfers = true;
  return c;
}

void DdpgMethod::SavePolicy(const DdpgAgent& agent, DdpgFile file, const std::string& path) const {
  file.settings = params().Values();
  file.settings.erase("save");
  file.settings.erase("policy");
  auto flat = [](const DdpgAgent::Vector& v) {
    return std::vector<float>(v.data(), v.data() + v.size());
  };
  file.actor_parameters = flat(agent.evaluation_actor().parameters());
  file.critic1_parameters = flat(agent.critic(0).parameters());
  if (options_.twin_critics) file.critic2_parameters = flat(agent.critic(1).parameters());
  SaveDdpgFile(path, file);
}

DdpgFile DdpgMethod::ExpectedFile(const std::string& scene) const {
  DdpgFile f;
  f.scene = scene;
  f.observation = options_.env.ObservationLayout();
  const int obs = options_.env.ObservationSize();
  f.actor = nn::MlpShape{obs, options_.hidden, 2}.ToString();
  f.critic = nn::MlpShape{obs + 2, options_.hidden, 1}.ToString();
  f.critics = options_.twin_critics ? 2 : 1;
  return f;
}

std::string DdpgMethod::Validate() const {
  if (const std::string bad = options_.Validate(); !bad.empty()) return bad;
  if (!options_.policy.empty()) {
    try {
      LoadDdpgFile(options_.policy, ExpectedFile(""), /*header_only=*/true);
    } catch (const method::ConfigError& e) {
      return std::string("policy: ") + e.what();
    }
  }
  return "";
}

namespace {

// The geodesic field is Dijkstra over maps::Lattice's step-1 8-connected moves, built in one
// piece without a deadline: on a 256 x 256 MovingAI map that alone takes seconds. Forecasts it as
// the lattice learners forecast their tables (issue 13; the forecast counts the clearance query
// that wall_margin makes); when it cannot fit the budget's time left, fills `result` as a timeout
// and returns true.
bool RefuseGeodesicOverBudget(const geometry::Problem& problem, const method::Budget& budget,
                              Clock::time_point t0, method::MethodResult* result) {
  LatticeMdpOptions field_lattice;
  field_lattice.actions = 8;
  field_lattice.step = 1;
  const SetupForecast forecast = ForecastLatticeMdpSetup(problem, field_lattice);
  result->extra["setup_forecast_s"] = forecast.seconds;
  const double left = budget.time_limit_s - SecondsSince(t0);
  if (forecast.seconds >= left) {
    result->status = method::Status::kTimeout;
    result->extra["lattice_cells"] = static_cast<double>(forecast.cells);
    AppendNote("the geodesic distance field (" + std::to_string(forecast.cells) +
                   " lattice cells) would take about " + method::FormatNumber(forecast.seconds) +
                   " s to build, more than the budget's " +
                   method::FormatNumber(std::max(0.0, left)) +
                   " s left: not built (distance=euclidean needs none)",
               result);
    result->planning_time_s = SecondsSince(t0);
    return true;
  }
  return false;
}

// What a rollout gives the result: its return, its account and, when it reaches the goal, its
// driven trajectory as the path.
void AttachRollout(const DriveRollout& r, method::MethodResult* result) {
  result->cumulative_reward = r.return_;
  result->extra["rollout_steps"] = static_cast<double>(r.steps);
  result->extra["rollout_end_x"] = r.end.x;
  result->extra["rollout_end_y"] = r.end.y;
  if (r.reached_goal) result->path = r.path;
}

}  // namespace

method::MethodResult DdpgMethod::Solve(const geometry::Problem& problem,
                                       const method::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  const auto deadline = DeadlineAfter(t0, budget.time_limit_s);
  method::MethodResult result;
  if (!problem.world->IsValid(problem.start)) {
    result.status = method::Status::kInvalidStart;
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  if (problem.InGoal(problem.start)) {
    result.status = method::Status::kExact;
    result.path = {problem.start};
    result.convergence_episodes = 0;
    result.convergence_time_s = 0.0;
    result.cumulative_reward = 0.0;
    result.note = "the start lies in the goal region";
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  if (options_.env.distance == DistanceKind::kGeodesic &&
      RefuseGeodesicOverBudget(problem, budget, t0, &result)) {
    return result;
  }
  DriveEnv env(problem, options_.env);
  if (options_.env.distance == DistanceKind::kGeodesic && !env.GoalReachable()) {
    result.status = method::Status::kInfeasible;
    AppendNote("no lattice path from the start to the goal (distance=geodesic)", &result);
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  DdpgAgent agent(env, options_, seed);
  result.extra["observation_size"] = env.observation_size();
  result.extra["actor_parameters"] = static_cast<double>(agent.actor().parameters().size());
  DdpgFile file = ExpectedFile(problem.scene_name);

  if (!options_.policy.empty()) {
    const DdpgFile loaded = LoadDdpgFile(options_.policy, file);
    using V = DdpgAgent::Vector;
    auto vec = [](const std::vector<float>& v) {
      return V(Eigen::Map<const V>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    agent.LoadParameters(
        vec(loaded.actor_parameters), vec(loaded.critic1_parameters),
        options_.twin_critics ? vec(loaded.critic2_parameters) : agent.critic(1).parameters());
    result.note = "policy loaded from " + options_.policy + ", no training";
    if (loaded.scene != problem.scene_name) {
      result.note += " (trained on scene '" + loaded.scene + "')";
    }
    const DriveRollout r = agent.Rollout();
    AttachRollout(r, &result);
    result.status = r.reached_goal ? method::Status::kExact : method::Status::kApproximate;
    if (!r.reached_goal) {
      AppendNote(std::string("the loaded actor's rollout ") +
                     (r.collided ? "collides" : "does not reach the goal"),
                 &result);
    }
    result.planning_time_s = SecondsSince(t0);
    return result;
  }

  ContinuousTrainingLog log(options_.convergence, budget.max_episodes, deadline);
  DriveRollout last;
  bool have_last = false;
  while (!log.Done()) {
    const DriveEpisode stats = agent.TrainEpisode(log.episodes(), deadline);
    // Every eval_interval episodes a noise-free rollout, whose length the following samples
    // carry as their greedy length.
    if (!log.Record(stats, log.Elapsed())) continue;
    last = agent.Rollout();
    have_last = true;
    log.Evaluate(last.reached_goal, last.length);
  }
  const bool converged = log.converged();
  log.Finish(&result);
  auto& extra = result.extra;
  extra["env_steps"] = static_cast<double>(agent.env_steps());
  extra["gradient_steps"] = static_cast<double>(agent.gradient_steps());
  extra["final_noise_sigma"] = agent.noise_sigma();
  extra["recent_critic_loss"] = agent.recent_critic_loss();
  // The returned path: the last evaluation's when it converged there, else a fresh rollout
  // of the final actor.
  if (!converged || !have_last) last = agent.Rollout();
  AttachRollout(last, &result);
  if (!options_.save.empty()) SavePolicy(agent, file, options_.save);
  result.status = converged ? method::Status::kExact : method::Status::kTimeout;
  if (!converged && !last.reached_goal) {
    AppendNote(std::string("the noise-free rollout ") +
                   (last.collided ? "collides" : "does not reach the goal"),
               &result);
  }
  result.planning_time_s = SecondsSince(t0);
  return result;
}

method::TrainingResult DdpgMethod::Train(const std::vector<const geometry::Problem*>& problems,
                                         const method::Budget& budget, uint64_t seed,
                                         const std::string& save_path) {
  const auto t0 = Clock::now();
  const auto deadline = DeadlineAfter(t0, budget.time_limit_s);
  method::TrainingResult result;
  auto refuse = [&](method::Status status, const std::string& why) {
    result.status = status;
    result.note = why + "; nothing saved";
    result.train_s = SecondsSince(t0);
    return result;
  };
  if (problems.empty()) return refuse(method::Status::kInfeasible, "no problems to train on");
  if (!options_.policy.empty()) {
    return refuse(method::Status::kInfeasible,
                  "policy= drives a saved actor; training across scenes starts from scratch");
  }
  // One environment per problem; the agent moves between them (DdpgAgent::set_env), keeping
  // its networks and its replay ring, so its experience mixes the scenes.
  std::vector<std::unique_ptr<DriveEnv>> envs;
  std::string scenes;
  for (const geometry::Problem* p : problems) {
    const std::string name = p->scene_name.empty() ? "?" : p->scene_name;
    if (!p->world->IsValid(p->start)) {
      return refuse(method::Status::kInvalidStart, "the start of " + name + " is not valid");
    }
    envs.push_back(std::make_unique<DriveEnv>(*p, options_.env));
    if (options_.env.distance == DistanceKind::kGeodesic && !envs.back()->GoalReachable()) {
      return refuse(method::Status::kInfeasible,
                    "no lattice path from the start to the goal in " + name);
    }
    scenes += (scenes.empty() ? "" : "+") + name;
  }
  DdpgAgent agent(*envs.front(), options_, seed);
  std::vector<TrajectoryConvergenceMonitor> monitors(
      problems.size(), TrajectoryConvergenceMonitor(options_.convergence));
  const long n = static_cast<long>(envs.size());
  // The log's own rule is not asked: the rule must hold on every problem, each its monitor.
  ContinuousTrainingLog log(options_.convergence, budget.max_episodes, deadline);
  bool converged = false;
  while (!log.Done() && !converged) {
    agent.set_env(*envs[log.episodes() % n]);
    const DriveEpisode stats = agent.TrainEpisode(log.episodes(), deadline);
    const double t = log.Elapsed();
    if (!log.Record(stats, t)) continue;
    converged = true;
    for (long k = 0; k < n; ++k) {
      agent.set_env(*envs[k]);
      const DriveRollout r = agent.Rollout();
      converged = monitors[k].Observe(log.episodes(), t, r.reached_goal, r.length) && converged;
    }
  }
  // The final actor on each problem: how many of them it solves.
  long solved = 0;
  for (long k = 0; k < n; ++k) {
    agent.set_env(*envs[k]);
    solved += agent.Rollout().reached_goal;
  }
  log.Finish(&result);
  result.extra["problems"] = static_cast<double>(n);
  result.extra["problems_solved"] = static_cast<double>(solved);
  result.extra["env_steps"] = static_cast<double>(agent.env_steps());
  result.extra["gradient_steps"] = static_cast<double>(agent.gradient_steps());
  result.status = converged ? method::Status::kExact : method::Status::kTimeout;
  result.note = "trained on " + std::to_string(n) + " problems (" + scenes + "): " +
                (converged ? "the convergence rule held on every one"
                           : "the budget ran out before the rule held on every one") +
                "; the final actor reaches the goal on " + std::to_string(solved) + " of them";
  if (!save_path.empty()) SavePolicy(agent, ExpectedFile("train:" + scenes), save_path);
  result.train_s = SecondsSince(t0);
  return result;
}

namespace {
std::unique_ptr<method::Method> MakeDdpg() { return std::make_unique<DdpgMethod>(); }
}  // namespace

method::MethodInfo DdpgInfo() {
  return {"ddpg",
          "deep deterministic policy gradient on the continuous differential drive: wheel "
          "speeds, exact arcs, 16 range rays, geodesic progress reward; TD3 refinements as "
          "options (twin_critics, target_smoothing, policy_delay)",
          MakeDdpg, kDdpgTimeLimitS};
}

}  // namespace planbench::learners
