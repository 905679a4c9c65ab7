#include "learners/common/lattice_options.h"

#include <algorithm>
#include <memory>

#include "learners/nn/mlp.h"

namespace planbench::learners {
namespace {

bool SameUse(const FieldUse& a, const FieldUse& b) {
  return a.reward == b.reward && a.shaping == b.shaping && a.init == b.init;
}

// potential_field: the FieldUse is the value; the record writes it as it was given ("on" and
// "reward+init" are the same uses, and saved records and experiment files use both), or by its
// canonical name once the uses no longer match that text.
void DeclareFieldUse(method::ParamSet& p, FieldUse* use) {
  auto spelling = std::make_shared<std::string>();
  p.DeclareText(
      "potential_field",
      "uses of the potential field U (Eq. 24-25): off | reward (r += j U) | shaping "
      "(gamma Phi(s') - Phi(s), Phi = -shaping_gain U) | init (Q0 = -init_gain U) | "
      "combinations joined by + | on (= reward+init)",
      [use, spelling](const std::string& text) -> std::string {
        FieldUse parsed;
        if (!ParseFieldUse(text, &parsed)) {
          return method::ParamSet::ExpectsOneOf(FieldUseChoices());
        }
        *use = parsed;
        *spelling = text;
        return "";
      },
      [use, spelling] {
        FieldUse written;
        if (!spelling->empty() && ParseFieldUse(*spelling, &written) && SameUse(written, *use)) {
          return *spelling;
        }
        return FieldUseName(*use);
      });
}

// schedule: one shape for both schedules (epsilon's and the temperature's).
void DeclareScheduleShape(method::ParamSet& p, ExplorationOptions* exploration) {
  p.DeclareText(
      "schedule",
      "schedule of epsilon / temperature over episodes: constant | linear | exponential "
      "(time constant *_decay episodes)",
      [exploration](const std::string& text) -> std::string {
        Schedule::Shape shape;
        if (!ParseScheduleShape(text, &shape)) {
          return method::ParamSet::ExpectsOneOf({"constant", "linear", "exponential"});
        }
        exploration->epsilon.shape = exploration->temperature.shape = shape;
        return "";
      },
      [exploration] { return std::string(ToString(exploration->epsilon.shape)); });
}

// The exploration policy and its schedules.
void DeclareExploration(method::ParamSet& p, ExplorationOptions* exploration) {
  ExplorationOptions& x = *exploration;
  p.DeclareChoice<ExplorationOptions::Kind>(
      "exploration", &x.kind, "epsilon-greedy | boltzmann (Eq. 22)",
      {{"epsilon-greedy", ExplorationOptions::Kind::kEpsilonGreedy},
       {"boltzmann", ExplorationOptions::Kind::kBoltzmann}});
  DeclareScheduleShape(p, &x);
  p.Declare("epsilon_start", &x.epsilon.start, "epsilon at the first episode", Within(0.0, 1.0));
  p.Declare("epsilon_end", &x.epsilon.end, "epsilon's limit", Within(0.0, 1.0));
  p.Declare("epsilon_decay", &x.epsilon.episodes, "episodes of epsilon's schedule", Above(0.0));
  p.Declare("temperature_start", &x.temperature.start, "Boltzmann temperature at the first episode",
            AtLeast(0.0));
  p.Declare("temperature_end", &x.temperature.end, "temperature's limit", AtLeast(0.0));
  p.Declare("temperature_decay", &x.temperature.episodes, "episodes of the temperature's schedule",
            Above(0.0));
}

}  // namespace

std::function<std::string(double)> AboveAtMost(double lo, double hi) {
  return [lo, hi](double v) {
    return v > lo && v <= hi
               ? ""
               : "must be in (" + method::FormatNumber(lo) + ", " + method::FormatNumber(hi) + "]";
  };
}

void DeclareHiddenLayers(method::ParamSet& p, std::vector<int>* hidden,
                         const std::string& description) {
  p.DeclareText(
      "hidden", description,
      [hidden](const std::string& text) -> std::string {
        std::vector<int> layers;
        if (!nn::ParseLayers(text, &layers)) {
          return "expects comma-separated positive widths (e.g. 64,64)";
        }
        if (!nn::MlpShape{1, layers, 1}.Validate().empty()) {
          return "expects at most 8 widths, each in [1, 4096]";
        }
        *hidden = layers;
        return "";
      },
      [hidden] {
        std::string text;
        for (int h : *hidden) text += (text.empty() ? "" : ",") + std::to_string(h);
        return text;
      });
}

const std::vector<std::string>& FieldUseChoices() {
  static const std::vector<std::string> kChoices = {
      "off",         "on",           "reward",
      "shaping",     "init",         "reward+shaping",
      "reward+init", "shaping+init", "reward+shaping+init"};
  return kChoices;
}

bool ParseFieldUse(const std::string& text, FieldUse* use) {
  const auto& choices = FieldUseChoices();
  if (std::find(choices.begin(), choices.end(), text) == choices.end()) return false;
  *use = FieldUse{};
  if (text == "off") return true;
  if (text == "on") {
    use->reward = use->init = true;
    return true;
  }
  use->reward = text.find("reward") != std::string::npos;
  use->shaping = text.find("shaping") != std::string::npos;
  use->init = text.find("init") != std::string::npos;
  return true;
}

std::string FieldUseName(const FieldUse& use) {
  if (!use.reward && !use.shaping && !use.init) return "off";
  if (use.reward && !use.shaping && use.init) return "on";
  std::string name;
  if (use.reward) name = "reward";
  if (use.shaping) name += std::string(name.empty() ? "" : "+") + "shaping";
  if (use.init) name += std::string(name.empty() ? "" : "+") + "init";
  return name;
}

void ApplyCondition(Condition condition, LatticeMdpOptions* mdp) {
  struct Row {
    int actions, step, headings;
    bool field;
  };
  // Table 1's rows, M1 to M6.
  static constexpr Row kRows[] = {{4, 1, 1, false}, {8, 1, 1, false}, {8, 3, 1, false},
                                  {4, 3, 8, false}, {4, 1, 1, true},  {4, 3, 8, true}};
  const Row& row = kRows[static_cast<int>(condition)];
  mdp->actions = row.actions;
  mdp->step = row.step;
  mdp->headings = row.headings;
  mdp->field_use = FieldUse{};
  mdp->field_use.reward = mdp->field_use.init = row.field;
}

LatticeLearnerOptions ConditionPreset(Condition condition) {
  LatticeLearnerOptions o;
  ApplyCondition(condition, &o.mdp);
  return o;
}

LatticeLearnerOptions NetworkLearnerPreset(Condition condition) {
  LatticeLearnerOptions o = ConditionPreset(condition);
  o.mdp.discount = 0.95;
  o.mdp.reward.collision_penalty = 30.0;
  o.episodes.max_episode_steps = 200;
  return o;
}

std::string EpisodeOptions::Validate() const {
  if (max_episode_steps < 0) return "max_episode_steps must be >= 0";
  return exploration.Validate();
}

void LatticeLearnerOptions::Declare(method::ParamSet& p, Uses uses) {
  // The M-conditions of Table 1.
  p.Declare("actions", &mdp.actions,
            "4 or 8 actions: compass E,N,W,S / all 8 (headings=1); with headings=8 relative "
            "{forward, +-45 deg, reverse} / {forward, +-45, +-90, +-135, reverse}",
            OneOf(4, 8));
  p.Declare("step", &mdp.step, "action step in lattice units (the paper's 1 or 3)",
            IntWithin(1, 20));
  p.Declare("headings", &mdp.headings,
            "1: state = lattice point (40x40); 8: x 8 headings (40x40x8)", OneOf(1, 8));
  DeclareFieldUse(p, &mdp.field_use);
  // Rewards.
  p.DeclareChoice<BaseReward>("reward", &mdp.reward.base,
                              "base reward: progress (Eq. 16, lattice units toward the goal) | "
                              "discrete (Eq. 17, +1 best / -1 worst action) | sparse (none)",
                              {{"progress", BaseReward::kProgress},
                               {"discrete", BaseReward::kDiscrete},
                               {"sparse", BaseReward::kSparse}});
  p.Declare("progress_gain", &mdp.reward.progress_gain,
            "reward per lattice unit of progress (Eq. 16)");
  p.Declare("discrete_gain", &mdp.reward.discrete_gain,
            "magnitude of the discrete reward (Eq. 17)");
  p.Declare("goal_reward", &mdp.reward.goal_reward, "reward on reaching the goal region");
  p.Declare("collision_penalty", &mdp.reward.collision_penalty,
            "penalty of a colliding move (episode fails)");
  p.Declare("step_cost", &mdp.reward.step_cost, "cost of every move");
  p.Declare(
      "distance_cost", &mdp.reward.distance_cost,
      "cost per distance moved, in units of the longest move (step, x sqrt 2 with diagonals)");
  // The potential field.
  p.Declare("field_attractive_gain", &mdp.field.attractive_gain,
            "k of Eq. 24, U_att = k/2 (|X - X_g| / bounds diagonal)^2", AtLeast(0.0));
  p.Declare("field_repulsive_gain", &mdp.field.repulsive_gain,
            "eta of the repulsive term eta/2 (1/rho - 1/rho0)^2 near obstacles (0 = off)",
            AtLeast(0.0));
  p.Declare("field_repulsive_range", &mdp.field.repulsive_range,
            "rho0: clearance (lattice units) below which the repulsive term acts", AtLeast(0.5));
  p.Declare("field_reward_gain", &mdp.field_reward_gain,
            "j of Eq. 25: r += j U(X') (negative attracts)");
  p.Declare("field_shaping_gain", &mdp.shaping_gain, "shaping potential Phi = -gain U");
  if (uses.q_values) {
    p.Declare("field_init_gain", &mdp.init_gain, "initial Q(s,a) = q_init - gain U(landing point)");
    p.Declare("q_init", &mdp.q_init, "constant initial Q-value");
  }
  if (uses.exploration) DeclareExploration(p, &episodes.exploration);
  // The learning problem.
  p.Declare("discount", &mdp.discount, "gamma in [0, 1]", Within(0.0, 1.0));
  p.Declare("max_episode_steps", &episodes.max_episode_steps,
            "moves before an episode is cut (0 = number of valid lattice points)", LongAtLeast(0));
  p.Declare("convergence_window", &convergence.window,
            "K: converged when the greedy path reaches the goal unchanged for K episodes",
            IntAtLeast(1));
}

std::string LatticeLearnerOptions::Validate() const {
  std::string bad = mdp.Validate();
  if (bad.empty()) bad = episodes.Validate();
  if (bad.empty()) bad = convergence.Validate();
  if (!bad.empty()) return bad;
  const ExplorationOptions& x = episodes.exploration;
  if (x.epsilon.shape != x.temperature.shape) {
    return "schedule: epsilon's and the temperature's shapes differ (the parameter sets both)";
  }
  // Uses of the potential field that would change nothing: the user asked for the field and
  // would silently run without it.
  const FieldUse& use = mdp.field_use;
  const std::string uses = "potential_field=" + FieldUseName(use);
  if ((use.reward || use.shaping || use.init) && mdp.field.attractive_gain == 0.0 &&
      mdp.field.repulsive_gain == 0.0) {
    return uses +
           " needs a field, but field_attractive_gain and field_repulsive_gain are both 0 "
           "(U = 0 everywhere)";
  }
  if (use.reward && mdp.field_reward_gain == 0.0) {
    return uses + " adds j U to the reward, but field_reward_gain (j) is 0";
  }
  if (use.shaping && mdp.shaping_gain == 0.0) {
    return uses + " shapes the reward with Phi = -gain U, but field_shaping_gain is 0";
  }
  if (use.init && mdp.init_gain == 0.0) {
    return uses + " seeds Q0 = q_init - gain U, but field_init_gain is 0";
  }
  return "";
}

}  // namespace planbench::learners
