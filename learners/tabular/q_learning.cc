#include "learners/tabular/q_learning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "geometry/errors.h"
#include "geometry/world.h"
#include "learners/tabular/q_table.h"

namespace planbench::learners {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::function<std::string(int)> OneOf(int a, int b) {
  return [a, b](int v) {
    return v == a || v == b ? "" : "must be " + std::to_string(a) + " or " + std::to_string(b);
  };
}
std::function<std::string(double)> AtLeast(double lo) {
  return [lo](double v) { return v >= lo ? "" : "must be >= " + std::to_string(lo); };
}
std::function<std::string(double)> Within(double lo, double hi) {
  return [lo, hi](double v) {
    return v >= lo && v <= hi
               ? ""
               : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}

// "off", "on" (the paper's reading: the literal reward term plus the seeded initial Q-values),
// or a '+'-joined combination of reward, shaping and init.
const std::vector<std::string> kFieldChoices = {
    "off",         "on",           "reward",
    "shaping",     "init",         "reward+shaping",
    "reward+init", "shaping+init", "reward+shaping+init"};

FieldUse ParseFieldUse(const std::string& text) {
  FieldUse use;
  if (text == "off") return use;
  if (text == "on") {
    use.reward = use.init = true;
    return use;
  }
  use.reward = text.find("reward") != std::string::npos;
  use.shaping = text.find("shaping") != std::string::npos;
  use.init = text.find("init") != std::string::npos;
  return use;
}

}  // namespace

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
      visit_stamp_(mdp.num_states(), 0) {}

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
  rollout_.states.clear();
  rollout_.reached_goal = rollout_.collided = rollout_.looped = false;
  rollout_.return_ = 0.0;
  if (++stamp_ == 0) {
    std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0);
    stamp_ = 1;
  }
  const int num_actions = mdp_.num_actions();
  int s = mdp_.start_state();
  rollout_.states.push_back(s);
  visit_stamp_[s] = stamp_;
  if (mdp_.IsGoal(s)) {
    rollout_.reached_goal = true;
    return rollout_;
  }
  // A loop-free rollout visits each state at most once, so this bound is never the reason to stop.
  for (int t = 0; t <= mdp_.num_valid_states(); ++t) {
    const int a = ArgMax(q_.data() + static_cast<size_t>(s) * num_actions, num_actions);
    const LatticeMdp::Transition& tr = mdp_.Step(s, a);
    rollout_.return_ += tr.reward;
    if (tr.outcome == LatticeMdp::kCollision) {
      rollout_.collided = true;
      break;
    }
    rollout_.states.push_back(tr.next);
    if (tr.outcome == LatticeMdp::kGoal) {
      rollout_.reached_goal = true;
      break;
    }
    if (visit_stamp_[tr.next] == stamp_) {
      rollout_.looped = true;
      break;
    }
    visit_stamp_[tr.next] = stamp_;
    s = tr.next;
  }
  return rollout_;
}

QLearningMethod::QLearningMethod() {
  auto& p = params();
  // The M-conditions of Table 1.
  p.Declare("actions", &actions_,
            "4 or 8 actions: compass E,N,W,S / all 8 (headings=1); with headings=8 relative "
            "{forward, +-45 deg, reverse} / {forward, +-45, +-90, +-135, reverse}",
            OneOf(4, 8));
  p.Declare("step", &step_, "action step in lattice units (the paper's 1 or 3)",
            [](int v) { return v >= 1 && v <= 20 ? "" : "must be in [1, 20]"; });
  p.Declare("headings", &headings_, "1: state = lattice point (40x40); 8: x 8 headings (40x40x8)",
            OneOf(1, 8));
  p.Declare("potential_field", &potential_field_,
            "uses of the potential field U (Eq. 24-25): off | reward (r += j U) | shaping "
            "(gamma Phi(s') - Phi(s), Phi = -shaping_gain U) | init (Q0 = -init_gain U) | "
            "combinations joined by + | on (= reward+init)",
            kFieldChoices);
  // Rewards.
  p.Declare("reward", &reward_,
            "base reward: progress (Eq. 16, lattice units toward the goal) | discrete (Eq. 17, "
            "+1 best / -1 worst action) | sparse (none)",
            {"progress", "discrete", "sparse"});
  p.Declare("progress_gain", &progress_gain_, "reward per lattice unit of progress (Eq. 16)");
  p.Declare("discrete_gain", &discrete_gain_, "magnitude of the discrete reward (Eq. 17)");
  p.Declare("goal_reward", &goal_reward_, "reward on reaching the goal region");
  p.Declare("collision_penalty", &collision_penalty_,
            "penalty of a colliding move (episode fails)");
  p.Declare("step_cost", &step_cost_, "cost of every move");
  p.Declare(
      "distance_cost", &distance_cost_,
      "cost per distance moved, in units of the longest move (step, x sqrt 2 with diagonals)");
  // The potential field.
  p.Declare("field_attractive_gain", &attractive_gain_,
            "k of Eq. 24, U_att = k/2 (|X - X_g| / bounds diagonal)^2", AtLeast(0.0));
  p.Declare("field_repulsive_gain", &repulsive_gain_,
            "eta of the repulsive term eta/2 (1/rho - 1/rho0)^2 near obstacles (0 = off)",
            AtLeast(0.0));
  p.Declare("field_repulsive_range", &repulsive_range_,
            "rho0: clearance (lattice units) below which the repulsive term acts", AtLeast(0.5));
  p.Declare("field_reward_gain", &field_reward_gain_,
            "j of Eq. 25: r += j U(X') (negative attracts)");
  p.Declare("field_shaping_gain", &shaping_gain_, "shaping potential Phi = -gain U");
  p.Declare("field_init_gain", &init_gain_, "initial Q(s,a) = q_init - gain U(landing point)");
  p.Declare("q_init", &q_init_, "constant initial Q-value");
  // The learner.
  p.Declare("exploration", &exploration_, "epsilon-greedy | boltzmann (Eq. 22)",
            {"epsilon-greedy", "boltzmann"});
  p.Declare("schedule", &schedule_,
            "schedule of epsilon / temperature over episodes: constant | linear | exponential "
            "(time constant *_decay episodes)",
            {"constant", "linear", "exponential"});
  p.Declare("epsilon_start", &epsilon_start_, "epsilon at the first episode", Within(0.0, 1.0));
  p.Declare("epsilon_end", &epsilon_end_, "epsilon's limit", Within(0.0, 1.0));
  p.Declare("epsilon_decay", &epsilon_decay_, "episodes of epsilon's schedule", AtLeast(1e-9));
  p.Declare("temperature_start", &temperature_start_, "Boltzmann temperature at the first episode",
            AtLeast(0.0));
  p.Declare("temperature_end", &temperature_end_, "temperature's limit", AtLeast(0.0));
  p.Declare("temperature_decay", &temperature_decay_, "episodes of the temperature's schedule",
            AtLeast(1e-9));
  p.Declare("learning_rate", &learning_rate_, "alpha in (0, 1]", Within(1e-12, 1.0));
  p.Declare("discount", &discount_, "gamma in [0, 1]", Within(0.0, 1.0));
  p.Declare("max_episode_steps", &max_episode_steps_,
            "moves before an episode is cut (0 = number of valid lattice points)",
            [](long v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare(
      "replay_sweeps", &replay_sweeps_,
      "backward replays of each episode's transitions at its end (0 = plain online Q-learning)",
      [](int v) { return v >= 0 && v <= 100 ? "" : "must be in [0, 100]"; });
  p.Declare("convergence_window", &convergence_window_,
            "K: converged when the greedy path reaches the goal unchanged for K episodes",
            [](int v) { return v >= 1 ? "" : "must be >= 1"; });
  p.Declare("save", &save_, "save the trained Q-table to this file (planbench plan --save)");
  p.Declare("policy", &policy_, "load the Q-table from this file instead of training (--policy)");
}

geometry::Capabilities QLearningMethod::capabilities() const {
  geometry::Capabilities c;
  c.learns = true;
  return c;
}

LatticeMdpOptions QLearningMethod::MdpOptions() const {
  LatticeMdpOptions o;
  o.actions = actions_;
  o.step = step_;
  o.headings = headings_;
  o.reward.base = reward_ == "discrete" ? BaseReward::kDiscrete
                  : reward_ == "sparse" ? BaseReward::kSparse
                                        : BaseReward::kProgress;
  o.reward.progress_gain = progress_gain_;
  o.reward.discrete_gain = discrete_gain_;
  o.reward.goal_reward = goal_reward_;
  o.reward.collision_penalty = collision_penalty_;
  o.reward.step_cost = step_cost_;
  o.reward.distance_cost = distance_cost_;
  o.field.attractive_gain = attractive_gain_;
  o.field.repulsive_gain = repulsive_gain_;
  o.field.repulsive_range = repulsive_range_;
  o.field_use = ParseFieldUse(potential_field_);
  o.field_reward_gain = field_reward_gain_;
  o.shaping_gain = shaping_gain_;
  o.init_gain = init_gain_;
  o.q_init = q_init_;
  o.discount = discount_;
  const std::string bad = o.Validate();
  if (!bad.empty()) throw geometry::ConfigError("q-learning", 0, bad);
  return o;
}

QLearningOptions QLearningMethod::LearnerOptions() const {
  QLearningOptions o;
  o.learning_rate = learning_rate_;
  o.discount = discount_;
  o.exploration.kind = exploration_ == "boltzmann" ? ExplorationOptions::Kind::kBoltzmann
                                                   : ExplorationOptions::Kind::kEpsilonGreedy;
  Schedule::Shape shape = Schedule::Shape::kExponential;
  ParseScheduleShape(schedule_, &shape);
  o.exploration.epsilon = {shape, epsilon_start_, epsilon_end_, epsilon_decay_};
  o.exploration.temperature = {shape, temperature_start_, temperature_end_, temperature_decay_};
  o.max_episode_steps = max_episode_steps_;
  o.replay_sweeps = replay_sweeps_;
  o.convergence.window = convergence_window_;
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
  auto finish = [&](geometry::Status status, const std::string& note) {
    result.status = status;
    if (!note.empty()) result.note += (result.note.empty() ? "" : "; ") + note;
    result.planning_time_s = SecondsSince(t0);
    return result;
  };
  if (mdp.start_state() < 0) {
    return finish(geometry::Status::kInvalidStart,
                  "no valid lattice point within half a spacing of the start");
  }
  if (lattice.goal_cell() < 0) {
    return finish(geometry::Status::kInvalidGoal, "no valid lattice point in the goal region");
  }
  const geometry::Pose2 start_point = mdp.StatePose(mdp.start_state());
  const bool start_on_lattice = geometry::Distance(start_point, problem.start) <= 1e-9;
  if (!start_on_lattice && !problem.world->IsMotionValid(problem.start, start_point)) {
    return finish(geometry::Status::kInvalidStart,
                  "the start cannot reach its nearest lattice point collision-free");
  }

  if (!mdp.GoalReachable()) {
    // A property of the MDP, not of learning: no action sequence reaches the goal (with step k
    // the robot stays on the lattice points congruent to the start modulo k), so no amount of
    // training can; say so instead of spending the budget.
    return finish(geometry::Status::kInfeasible,
                  "the goal is not reachable on this lattice MDP (step " + std::to_string(step_) +
                      ": the robot only stands on lattice points congruent to the start modulo the "
                      "step, and every route to the goal leaves them)");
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
    ConvergenceMonitor monitor(learner_options.convergence);
    std::vector<int64_t> signature;
    const auto t_train = Clock::now();
    long episode = 0, total_steps = 0, collisions = 0, goals = 0;
    if (mdp.IsGoal(mdp.start_state())) {
      converged = true;  // nothing to learn: the start lies in the goal region
      result.convergence_episodes = 0;
      result.convergence_time_s = 0.0;
    }
    while (!converged && episode < budget.max_episodes && SecondsSince(t0) < budget.time_limit_s) {
      const EpisodeStats stats = agent.TrainEpisode(episode);
      ++episode;
      total_steps += stats.steps;
      collisions += stats.collided;
      goals += stats.reached_goal;
      const double t = SecondsSince(t_train);
      result.learning_curve.push_back({episode, t, stats.return_, stats.steps, stats.reached_goal});
      const Rollout& rollout = agent.GreedyRollout();
      signature.assign(rollout.states.begin(), rollout.states.end());
      converged = monitor.Observe(episode, t, rollout.reached_goal, signature);
    }
    if (monitor.converged()) {
      result.convergence_episodes = *monitor.convergence_episode();
      result.convergence_time_s = *monitor.convergence_time_s();
    }
    result.extra["episodes"] = static_cast<double>(episode);
    result.extra["train_s"] = SecondsSince(t_train);
    result.extra["total_steps"] = static_cast<double>(total_steps);
    result.extra["collision_episodes"] = static_cast<double>(collisions);
    result.extra["goal_episodes"] = static_cast<double>(goals);
    result.extra["longest_stable_run"] = monitor.longest_run();
    result.extra["final_exploration"] = agent.exploration_value();
    if (monitor.first_goal_episode()) {
      result.extra["first_goal_episode"] = static_cast<double>(*monitor.first_goal_episode());
    }
    if (!mdp.IsGoal(mdp.start_state())) result.note = monitor.Summary();
  }

  const Rollout& rollout = agent.GreedyRollout();
  result.cumulative_reward = rollout.return_;
  result.extra["greedy_moves"] = static_cast<double>(rollout.states.size() - 1);
  if (rollout.reached_goal) {
    geometry::Path path{problem.start};
    if (!start_on_lattice) path.push_back(start_point);
    for (size_t i = 1; i < rollout.states.size(); ++i)
      path.push_back(mdp.StatePose(rollout.states[i]));
    geometry::AssignSegmentHeadings(path);
    path.front().theta = problem.start.theta;
    result.path = std::move(path);
  }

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

  geometry::Status status;
  std::string note;
  if (!policy_.empty()) {
    status = rollout.reached_goal ? geometry::Status::kExact : geometry::Status::kApproximate;
    if (!rollout.reached_goal) {
      note = std::string("the loaded policy's greedy rollout does not reach the goal (it ") +
             (rollout.collided ? "collides"
              : rollout.looped ? "loops"
                               : "stops") +
             " after " + std::to_string(rollout.states.size() - 1) + " moves)";
    }
  } else {
    status = converged ? geometry::Status::kExact : geometry::Status::kTimeout;
    if (!converged && !rollout.reached_goal) note = "the greedy rollout does not reach the goal";
  }
  return finish(status, note);
}

geometry::MethodInfo QLearningInfo() {
  return {"q-learning",
          "tabular Q-learning on the lattice MDP (epsilon-greedy / Boltzmann, potential field), "
          "Table 1 conditions by actions/step/headings/potential_field",
          [] { return std::unique_ptr<geometry::Method>(new QLearningMethod()); }};
}

}  // namespace planbench::learners
