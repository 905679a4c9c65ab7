#include "learners/common/lattice_params.h"

#include "geometry/errors.h"

namespace planbench::learners {

const std::vector<std::string>& FieldUseChoices() {
  static const std::vector<std::string> kChoices = {
      "off",         "on",           "reward",
      "shaping",     "init",         "reward+shaping",
      "reward+init", "shaping+init", "reward+shaping+init"};
  return kChoices;
}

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

void LatticeLearnerParams::Declare(geometry::ParamSet& p) {
  // The M-conditions of Table 1.
  p.Declare("actions", &actions,
            "4 or 8 actions: compass E,N,W,S / all 8 (headings=1); with headings=8 relative "
            "{forward, +-45 deg, reverse} / {forward, +-45, +-90, +-135, reverse}",
            OneOf(4, 8));
  p.Declare("step", &step, "action step in lattice units (the paper's 1 or 3)",
            [](int v) { return v >= 1 && v <= 20 ? "" : "must be in [1, 20]"; });
  p.Declare("headings", &headings, "1: state = lattice point (40x40); 8: x 8 headings (40x40x8)",
            OneOf(1, 8));
  p.Declare("potential_field", &potential_field,
            "uses of the potential field U (Eq. 24-25): off | reward (r += j U) | shaping "
            "(gamma Phi(s') - Phi(s), Phi = -shaping_gain U) | init (Q0 = -init_gain U) | "
            "combinations joined by + | on (= reward+init)",
            FieldUseChoices());
  // Rewards.
  p.Declare("reward", &reward,
            "base reward: progress (Eq. 16, lattice units toward the goal) | discrete (Eq. 17, "
            "+1 best / -1 worst action) | sparse (none)",
            {"progress", "discrete", "sparse"});
  p.Declare("progress_gain", &progress_gain, "reward per lattice unit of progress (Eq. 16)");
  p.Declare("discrete_gain", &discrete_gain, "magnitude of the discrete reward (Eq. 17)");
  p.Declare("goal_reward", &goal_reward, "reward on reaching the goal region");
  p.Declare("collision_penalty", &collision_penalty, "penalty of a colliding move (episode fails)");
  p.Declare("step_cost", &step_cost, "cost of every move");
  p.Declare(
      "distance_cost", &distance_cost,
      "cost per distance moved, in units of the longest move (step, x sqrt 2 with diagonals)");
  // The potential field.
  p.Declare("field_attractive_gain", &attractive_gain,
            "k of Eq. 24, U_att = k/2 (|X - X_g| / bounds diagonal)^2", AtLeast(0.0));
  p.Declare("field_repulsive_gain", &repulsive_gain,
            "eta of the repulsive term eta/2 (1/rho - 1/rho0)^2 near obstacles (0 = off)",
            AtLeast(0.0));
  p.Declare("field_repulsive_range", &repulsive_range,
            "rho0: clearance (lattice units) below which the repulsive term acts", AtLeast(0.5));
  p.Declare("field_reward_gain", &field_reward_gain,
            "j of Eq. 25: r += j U(X') (negative attracts)");
  p.Declare("field_shaping_gain", &shaping_gain, "shaping potential Phi = -gain U");
  p.Declare("field_init_gain", &init_gain, "initial Q(s,a) = q_init - gain U(landing point)");
  p.Declare("q_init", &q_init, "constant initial Q-value");
  // Exploration.
  p.Declare("exploration", &exploration, "epsilon-greedy | boltzmann (Eq. 22)",
            {"epsilon-greedy", "boltzmann"});
  p.Declare("schedule", &schedule,
            "schedule of epsilon / temperature over episodes: constant | linear | exponential "
            "(time constant *_decay episodes)",
            {"constant", "linear", "exponential"});
  p.Declare("epsilon_start", &epsilon_start, "epsilon at the first episode", Within(0.0, 1.0));
  p.Declare("epsilon_end", &epsilon_end, "epsilon's limit", Within(0.0, 1.0));
  p.Declare("epsilon_decay", &epsilon_decay, "episodes of epsilon's schedule", AtLeast(1e-9));
  p.Declare("temperature_start", &temperature_start, "Boltzmann temperature at the first episode",
            AtLeast(0.0));
  p.Declare("temperature_end", &temperature_end, "temperature's limit", AtLeast(0.0));
  p.Declare("temperature_decay", &temperature_decay, "episodes of the temperature's schedule",
            AtLeast(1e-9));
  // The learning problem.
  p.Declare("discount", &discount, "gamma in [0, 1]", Within(0.0, 1.0));
  p.Declare("max_episode_steps", &max_episode_steps,
            "moves before an episode is cut (0 = number of valid lattice points)",
            [](long v) { return v >= 0 ? "" : "must be >= 0"; });
  p.Declare("convergence_window", &convergence_window,
            "K: converged when the greedy path reaches the goal unchanged for K episodes",
            [](int v) { return v >= 1 ? "" : "must be >= 1"; });
}

LatticeMdpOptions LatticeLearnerParams::MdpOptions(const std::string& method) const {
  LatticeMdpOptions o;
  o.actions = actions;
  o.step = step;
  o.headings = headings;
  o.reward.base = reward == "discrete" ? BaseReward::kDiscrete
                  : reward == "sparse" ? BaseReward::kSparse
                                       : BaseReward::kProgress;
  o.reward.progress_gain = progress_gain;
  o.reward.discrete_gain = discrete_gain;
  o.reward.goal_reward = goal_reward;
  o.reward.collision_penalty = collision_penalty;
  o.reward.step_cost = step_cost;
  o.reward.distance_cost = distance_cost;
  o.field.attractive_gain = attractive_gain;
  o.field.repulsive_gain = repulsive_gain;
  o.field.repulsive_range = repulsive_range;
  o.field_use = ParseFieldUse(potential_field);
  o.field_reward_gain = field_reward_gain;
  o.shaping_gain = shaping_gain;
  o.init_gain = init_gain;
  o.q_init = q_init;
  o.discount = discount;
  const std::string bad = o.Validate();
  if (!bad.empty()) throw geometry::ConfigError(method, 0, bad);
  return o;
}

ExplorationOptions LatticeLearnerParams::Exploration() const {
  ExplorationOptions o;
  o.kind = exploration == "boltzmann" ? ExplorationOptions::Kind::kBoltzmann
                                      : ExplorationOptions::Kind::kEpsilonGreedy;
  Schedule::Shape shape = Schedule::Shape::kExponential;
  ParseScheduleShape(schedule, &shape);
  o.epsilon = {shape, epsilon_start, epsilon_end, epsilon_decay};
  o.temperature = {shape, temperature_start, temperature_end, temperature_decay};
  return o;
}

ConvergenceOptions LatticeLearnerParams::Convergence() const {
  ConvergenceOptions o;
  o.window = convergence_window;
  return o;
}

}  // namespace planbench::learners
