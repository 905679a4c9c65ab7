#include "learners/hrl/hrl_method.h"

#include <optional>
#include <vector>

#include "learners/common/lattice_learning.h"
#include "learners/hrl/hop_controller.h"
#include "learners/hrl/option_table.h"
#include "learners/hrl/scripted_controller.h"
#include "method/errors.h"

namespace planbench::learners {

HrlDdpgMethodOptions HrlDdpgDefaults() {
  HrlDdpgMethodOptions o;
  o.low_level = LowLevel::kDdpg;
  LatticeMdpOptions& mdp = o.lattice.mdp;
  mdp.actions = 4;
  mdp.step = 3;
  mdp.headings = 8;
  // gamma per unit of tau (one straight full-speed lattice move). A hop that turns first lasts
  // longer: with step 1 and dt 0.5 s a quarter turn costs 2 control steps where the move is 1,
  // so a turning hop is tau = 3. 0.997 a unit is about q-learning's 0.99 a move over such hops;
  // with 0.99 a unit (0.97 a turning hop) M1 never reached P1's goal in 5000 episodes (seed 1):
  // too short a horizon to fill P1's local minima, as gamma 0.9 is for q-learning.
  mdp.discount = 0.997;
  o.lattice.episodes.max_episode_steps = 200;
  return o;
}

HrlDdpgMethod::HrlDdpgMethod() : options_(HrlDdpgDefaults()) {
  auto& p = params();
  options_.lattice.Declare(p);
  HighLevelOptions& h = options_.high;
  p.Declare("learning_rate", &h.learning_rate, "alpha of the high level's SMDP backup, in (0, 1]",
            AboveAtMost(0.0, 1.0));
  p.Declare("replay_sweeps", &h.replay_sweeps,
            "backward replays of each episode's option transitions at its end (0 = none)",
            IntWithin(0, 100));
  p.Declare("waypoint_tolerance", &h.waypoint_tolerance,
            "world units: an option has arrived when the robot's centre is this near its "
            "waypoint (the ddpg controller's training tolerance)",
            Above(0.0));
  p.Declare("option_max_steps", &h.option_max_steps,
            "control steps before an option times out (the episode then fails)",
            method::LongWithin(1, 100000));
  p.DeclareChoice<LowLevel>("low_level", &options_.low_level,
                            "what executes the options: ddpg (the goal-conditioned controller) | "
                            "scripted (turn in place, then drive straight: the ablation)",
                            {{"ddpg", LowLevel::kDdpg}, {"scripted", LowLevel::kScripted}});
  p.Declare("controller", &options_.controller,
            "low_level=ddpg: builtin (embedded at build time) | train (train one first, in the "
            "run's time) | a controller FILE");
  p.Declare("scripted_dt", &options_.scripted_dt, "low_level=scripted: seconds of one control step",
            Within(1e-3, 10.0));
  p.Declare("save", &options_.save,
            "save the high level's trained Q-table to this file (planbench plan --save)");
  p.Declare("policy", &options_.policy,
            "load the high level's Q-table from this file instead of training (--policy): "
            "for the scene and goal it was saved on");
}

method::Capabilities HrlDdpgMethod::capabilities() const {
  method::Capabilities c;
  c.kinematic = true;
  c.learns = true;
  // The ddpg controller is what carries over to other scenes; the scripted one has nothing
  // learned to carry, so an experiment's train_scenes leave it alone.
  c.transfers = options_.low_level == LowLevel::kDdpg;
  return c;
}

std::string HrlDdpgMethod::Validate() const {
  std::string bad = options_.lattice.Validate();
  if (bad.empty()) bad = options_.high.Validate();
  if (!bad.empty()) return bad;
  if (options_.controller.empty()) return "controller must be builtin, train or a FILE";
  if (options_.low_level == LowLevel::kScripted && options_.controller != "builtin") {
    return "controller applies to low_level=ddpg only (low_level=scripted has nothing to load "
           "or train)";
  }
  if (options_.low_level == LowLevel::kDdpg && options_.controller != "builtin" &&
      options_.controller != "train") {
    // A controller FILE: read (and kept for the runs) now, so that a bad one is refused before
    // any run, naming the file and line.
    try {
      loaded_controller_ = LoadHopController(options_.controller);
    } catch (const method::ConfigError& e) {
      return std::string("controller: ") + e.what();
    }
  }
  return CheckPolicyParameter(options_.policy, ReadOptionTableHeader, name());
}

std::shared_ptr<const WaypointController> HrlDdpgMethod::MakeController(uint64_t seed,
                                                                        Clock::time_point deadline,
                                                                        double* train_s,
                                                                        std::string* note) const {
  *train_s = 0.0;
  if (options_.low_level == LowLevel::kScripted) {
    return std::make_shared<ScriptedWaypointController>(options_.scripted_dt);
  }
  if (options_.controller == "train") {
    // A query without a controller trains one first, and its time is the query's.
    const auto t = Clock::now();
    HopTrainingResult trained = TrainHopController(HopTrainingOptions{}, seed, deadline, "");
    *train_s = SecondsSince(t);
    *note = std::string("controller trained in this run (") + method::ToString(trained.status) +
            ", " + std::to_string(trained.episodes) + " hops, held-out success " +
            method::FormatNumber(trained.held_out_success) + ")";
    if (!trained.note.empty()) *note += ": " + trained.note;
    return std::shared_ptr<const WaypointController>(std::move(trained.controller));
  }
  if (options_.controller == "builtin") {
    // Parsed once per method: a controller holds no episode state (WaypointController).
    if (!loaded_controller_) loaded_controller_ = BuiltinHopController();
    return loaded_controller_;
  }
  if (!loaded_controller_) loaded_controller_ = LoadHopController(options_.controller);
  return loaded_controller_;
}

method::MethodResult HrlDdpgMethod::Solve(const geometry::Problem& problem,
                                          const method::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  const auto deadline = DeadlineAfter(t0, budget.time_limit_s);
  method::MethodResult result;
  const LatticeLearnerOptions& lattice_options = options_.lattice;
  if (RefuseSetupOverBudget(problem, lattice_options.mdp, budget, t0, &result)) return result;
  const LatticeMdp mdp(problem, lattice_options.mdp);
  if (OutOfTime("while the lattice MDP was built", budget, t0, &result)) return result;
  if (RefuseUnlearnable(problem, mdp, t0, &result)) return result;
  const maps::Lattice& lattice = mdp.lattice();
  const PolicyShape shape{lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(),
                          lattice.step()};
  // The table is checked before a controller is trained for it.
  std::optional<OptionTableFile> loaded;
  if (!options_.policy.empty()) {
    loaded = LoadOptionTable(options_.policy, problem, shape, name());
  }
  double controller_train_s = 0.0;
  std::string controller_note;
  const std::shared_ptr<const WaypointController> controller =
      MakeController(seed, deadline, &controller_train_s, &controller_note);
  auto& extra = result.extra;
  extra["controller_train_s"] = controller_train_s;
  if (!controller) {
    result.status = method::Status::kTimeout;
    AppendNote(controller_note, &result);
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  HighLevelLearner agent(problem, mdp, lattice_options.episodes, options_.high, *controller, seed,
                         deadline);
  extra["setup_s"] = SecondsSince(t0);
  extra["max_episode_steps"] = static_cast<double>(agent.max_episode_steps());

  bool converged = false;
  if (loaded) {
    agent.q() = std::move(loaded->values);
    NoteLoadedPolicy(options_.policy, loaded->scene, problem, &result);
    extra["episodes"] = 0.0;
  } else if (OutOfTime("while the controller was trained", budget, t0, &result)) {
    return result;
  } else {
    // The episode loop of TrainUntilConverged, with the driven length of each greedy rollout
    // kept for the learning curve (TrainingLog's would be the waypoints' polyline).
    TrainingLog log(mdp, lattice_options.convergence, budget, t0);
    std::vector<std::optional<double>> driven_lengths;
    while (!log.Done()) {
      const EpisodeStats stats = agent.TrainEpisode(log.episodes());
      if (log.OutOfTime()) break;  // an episode cut by the deadline is not recorded
      const double t = log.Elapsed();
      const Rollout& rollout = agent.GreedyRollout();
      driven_lengths.push_back(
          rollout.reached_goal ? std::optional<double>(agent.last_rollout().length) : std::nullopt);
      log.Record(stats, t, rollout);
    }
    log.Finish(agent.exploration_value(), &result);
    converged = log.converged();
    if (result.learning_curve.size() == driven_lengths.size()) {
      for (size_t i = 0; i < driven_lengths.size(); ++i) {
        result.learning_curve[i].greedy_length = driven_lengths[i];
      }
    }
  }
  extra["options"] = static_cast<double>(agent.options());
  extra["option_collisions"] = static_cast<double>(agent.option_collisions());
  extra["option_timeouts"] = static_cast<double>(agent.option_timeouts());
  extra["train_control_steps"] = static_cast<double>(agent.control_steps());

  // The returned path: the greedy rollout driven once more, with its trajectory.
  const DrivenRollout& final = agent.Drive(/*trace=*/true);
  const Rollout& rollout = final.rollout;
  result.cumulative_reward = rollout.return_;
  extra["path_steps"] = static_cast<double>(rollout.states.size() - 1);
  extra["greedy_moves"] = static_cast<double>(rollout.states.size() - 1);
  extra["control_steps"] = static_cast<double>(final.control_steps);
  if (rollout.reached_goal) result.path = final.path;
  AppendNote(controller->Describe(), &result);
  AppendNote(controller_note, &result);

  if (!options_.save.empty()) {
    OptionTableFile file;
    file.method = name();
    file.scene = problem.scene_name;
    file.shape = shape;
    file.goal = GoalKey(problem);
    file.settings = PolicySettings(params().Values());
    file.values = agent.q();
    SaveOptionTable(options_.save, file);
  }
  if (loaded) {
    FinishLoadedResult(rollout, t0, &result);
  } else {
    FinishTrainedResult(converged, rollout, t0, &result);
  }
  if (final.timed_out) AppendNote("the greedy rollout's last option timed out", &result);
  return result;
}

method::TrainingResult HrlDdpgMethod::Train(const std::vector<const geometry::Problem*>& problems,
                                            const method::Budget& budget, uint64_t seed,
                                            const std::string& save_path) {
  const auto t0 = Clock::now();
  method::TrainingResult result;
  auto refuse = [&](const std::string& why) {
    result.status = method::Status::kInfeasible;
    result.note = why + "; nothing saved";
    result.train_s = SecondsSince(t0);
    return result;
  };
  if (problems.empty()) return refuse("no problems to train on");
  if (options_.low_level != LowLevel::kDdpg) {
    return refuse("low_level=scripted has no controller to train");
  }
  if (budget.max_episodes < 1) return refuse("the budget allows no training episodes");
  HopTrainingOptions hop_options;
  hop_options.max_episodes = budget.max_episodes;
  const HopTrainingResult trained = TrainHopController(
      problems, hop_options, seed, DeadlineAfter(t0, budget.time_limit_s), save_path);
  result.status = trained.status;
  result.episodes = trained.episodes;
  result.extra["held_out_success"] = trained.held_out_success;
  result.extra["held_out_hops"] = trained.held_out_hops;
  result.extra["evaluations"] = trained.evaluations;
  result.extra["env_steps"] = static_cast<double>(trained.env_steps);
  result.extra["problems"] = static_cast<double>(problems.size());
  result.note = "hop controller trained on " + std::to_string(problems.size()) +
                " problems' free space: " + trained.note +
                "; the high level learns on each test scene";
  result.train_s = SecondsSince(t0);
  return result;
}

namespace {
std::unique_ptr<method::Method> MakeHrlDdpg() { return std::make_unique<HrlDdpgMethod>(); }
}  // namespace

method::MethodInfo HrlDdpgInfo() {
  return {"hrl-ddpg",
          "hierarchical RL: SMDP Q-learning of the next lattice waypoint (options under the "
          "M-conditions actions/step/headings/potential_field), driven by a waypoint "
          "controller (low_level=ddpg | scripted); returns the driven trajectory",
          MakeHrlDdpg, kDeepLearnerTimeLimitS};
}

}  // namespace planbench::learners
