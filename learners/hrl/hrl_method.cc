#include "learners/hrl/hrl_method.h"

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "learners/common/lattice_driver.h"
#include "learners/common/lattice_learning.h"
#include "learners/hrl/hop_controller.h"
#include "learners/hrl/option_table.h"
#include "learners/hrl/scripted_controller.h"
#include "method/errors.h"

namespace planbench::learners {

HrlDdpgMethodOptions HrlDdpgDefaults() {
  HrlDdpgMethodOptions o;
  o.low_level = LowLevel::kDdpg;
  o.lattice = ConditionPreset(Condition::kM4);
  // gamma per unit of tau (one straight full-speed lattice move). A hop that turns first lasts
  // longer: with step 1 and dt 0.5 s a quarter turn costs 2 control steps where the move is 1,
  // so a turning hop is tau = 3. 0.997 a unit is about q-learning's 0.99 a move over such hops;
  // with 0.99 a unit (0.97 a turning hop) M1 never reached P1's goal in 5000 episodes (seed 1):
  // too short a horizon to fill P1's local minima, as gamma 0.9 is for q-learning.
  o.lattice.mdp.discount = 0.997;
  o.lattice.episodes.max_episode_steps = 200;
  return o;
}

HrlDdpgMethod::HrlDdpgMethod() : options_(HrlDdpgDefaults()) {
  auto& p = params();
  options_.lattice.Declare(p);
  HighLevelOptions& h = options_.high;
  p.Declare("learning_rate", &h.backup.learning_rate,
            "alpha of the high level's SMDP backup, in (0, 1]", AboveAtMost(0.0, 1.0));
  p.Declare("replay_sweeps", &h.backup.replay_sweeps,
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
  // A controller FILE is read when the parameter is set (and kept for the runs), so that a bad
  // one is refused before any run, naming the file and line.
  p.DeclareText(
      "controller",
      "low_level=ddpg: builtin (embedded at build time) | train (train one first, in the "
      "run's time) | a controller FILE",
      [this](const std::string& text) -> std::string {
        std::shared_ptr<const WaypointController> loaded;
        if (!text.empty() && text != "builtin" && text != "train") {
          try {
            loaded = LoadHopController(text);
          } catch (const method::ConfigError& e) {
            return std::string("cannot be loaded (controller: ") + e.what() + ")";
          }
        }
        options_.controller = text;
        controller_ = std::move(loaded);
        return "";
      },
      [this] { return options_.controller; });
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
  return CheckPolicyParameter(options_.policy, ReadOptionTableHeader, name());
}

std::shared_ptr<const WaypointController> HrlDdpgMethod::MakeController(uint64_t seed,
                                                                        Clock::time_point deadline,
                                                                        double* train_s,
                                                                        std::string* note) {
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
  // builtin: parsed once per method, at its first run (a controller holds no episode state,
  // WaypointController); a FILE was loaded when the parameter was set.
  if (!controller_) controller_ = BuiltinHopController();
  return controller_;
}

namespace {

/// hrl-ddpg's policy file: the high level's option table (option_table.h), for its scene and
/// goal.
class OptionTablePolicy : public TablePolicyFile {
 public:
  explicit OptionTablePolicy(std::string method) : method_(std::move(method)) {}
  void Read(const std::string& path, const geometry::Problem& problem,
            const PolicyShape& shape) override {
    OptionTableFile file = LoadOptionTable(path, problem, shape, method_);
    scene_ = std::move(file.scene);
    values_ = std::move(file.values);
  }
  void Save(const std::string& path, const geometry::Problem& problem, const PolicyShape& shape,
            const std::map<std::string, std::string>& settings) override {
    OptionTableFile file;
    file.method = method_;
    file.scene = problem.scene_name;
    file.shape = shape;
    file.goal = GoalKey(problem);
    file.settings = settings;
    file.values = *table_;
    SaveOptionTable(path, file);
  }

 private:
  std::string method_;
};

}  // namespace

/// One Solve of hrl-ddpg: the low level, the high level's agent and its table.
class HrlDdpgMethod::Parts : public LatticeSolveParts {
 public:
  Parts(HrlDdpgMethod& method, const geometry::Problem& problem, const method::Budget& budget,
        uint64_t seed)
      : method_(method), problem_(problem), budget_(budget), seed_(seed), file_(method.name()) {}

  LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point t0,
                          method::MethodResult* result) override {
    const auto deadline = DeadlineAfter(t0, budget_.time_limit_s);
    double train_s = 0.0;
    controller_ = method_.MakeController(seed_, deadline, &train_s, &controller_note_);
    result->extra["controller_train_s"] = train_s;
    if (!controller_) {
      result->status = method::Status::kTimeout;
      AppendNote(controller_note_, result);
      result->planning_time_s = SecondsSince(t0);
      return nullptr;
    }
    const HrlDdpgMethodOptions& o = method_.options_;
    HighLevelLearner& agent =
        high_.emplace(problem_, mdp, o.lattice.episodes, o.high, *controller_, seed_, deadline);
    file_.Bind(&agent.q());
    return agent_ = &agent;
  }
  PolicyFileAdapter& policy_file() override { return file_; }
  void RecordSetup(Clock::time_point t0, method::MethodResult* result) override {
    result->extra["setup_s"] = SecondsSince(t0);
  }
  bool BeforeTraining(const method::Budget& budget, Clock::time_point t0,
                      method::MethodResult* result) override {
    return !OutOfTime("while the controller was trained", budget, t0, result);
  }
  void AfterLoading(method::MethodResult* result) override { result->extra["episodes"] = 0.0; }
  /// The greedy rollout driven once more, with its trajectory: the returned path.
  const Rollout& FinalRollout(const geometry::Problem& /*problem*/, const LatticeMdp& /*mdp*/,
                              method::MethodResult* result) override {
    auto& extra = result->extra;
    extra["options"] = static_cast<double>(high_->options());
    extra["option_collisions"] = static_cast<double>(high_->option_collisions());
    extra["option_timeouts"] = static_cast<double>(high_->option_timeouts());
    extra["train_control_steps"] = static_cast<double>(high_->control_steps());
    const DrivenRollout& final = high_->Drive(/*trace=*/true);
    timed_out_ = final.timed_out;
    const Rollout& rollout = final.rollout;
    result->cumulative_reward = rollout.return_;
    extra["path_steps"] = static_cast<double>(rollout.states.size() - 1);
    extra["greedy_moves"] = static_cast<double>(rollout.states.size() - 1);
    extra["control_steps"] = static_cast<double>(final.control_steps);
    if (rollout.reached_goal) result->path = final.path;
    AppendNote(controller_->Describe(), result);
    AppendNote(controller_note_, result);
    return rollout;
  }
  void Conclude(method::MethodResult* result) override {
    if (timed_out_) AppendNote("the greedy rollout's last option timed out", result);
  }

 private:
  HrlDdpgMethod& method_;
  const geometry::Problem& problem_;
  const method::Budget& budget_;
  uint64_t seed_;
  OptionTablePolicy file_;
  std::shared_ptr<const WaypointController> controller_;
  std::string controller_note_;
  std::optional<HighLevelLearner> high_;
  bool timed_out_ = false;
};

std::string HrlDdpgMethod::CheckProblem(const geometry::Problem& problem) const {
  PolicyHeader header;
  const std::string bad = CheckPolicyShape(options_.policy, ReadOptionTableHeader, problem,
                                           options_.lattice.mdp, &header);
  if (!bad.empty() || options_.policy.empty()) return bad;
  // A high-level table serves its own scene and goal only (LoadOptionTable's checks).
  if (header.scene != problem.scene_name) {
    return "policy: " + options_.policy + " was learned on scene '" + header.scene +
           "' (a high-level table is reused only for its own scene and goal)";
  }
  const auto goal = header.keys.find("goal");
  if (goal == header.keys.end() || goal->second != GoalKey(problem)) {
    return "policy: " + options_.policy + " leads to another goal than this scene's " +
           GoalKey(problem);
  }
  return "";
}

method::MethodResult HrlDdpgMethod::Solve(const geometry::Problem& problem,
                                          const method::Budget& budget, uint64_t seed) {
  Parts parts(*this, problem, budget, seed);
  return SolveOnLattice(problem, budget, SolveConfig(options_, params()), parts);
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
