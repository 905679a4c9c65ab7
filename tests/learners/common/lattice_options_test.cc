#include "learners/common/lattice_options.h"

#include <gtest/gtest.h>

#include <string>

namespace planbench::learners {
namespace {

struct Declared {
  LatticeLearnerOptions options;
  method::ParamSet params;
  Declared() { options.Declare(params); }
};

TEST(LatticeLearnerOptions, ParametersWriteStraightIntoTheOptionStructs) {
  Declared d;
  EXPECT_EQ(d.params.Set("step", "3"), "");
  EXPECT_EQ(d.params.Set("collision_penalty", "50"), "");
  EXPECT_EQ(d.params.Set("field_repulsive_gain", "2"), "");
  EXPECT_EQ(d.params.Set("exploration", "boltzmann"), "");
  EXPECT_EQ(d.params.Set("schedule", "linear"), "");
  EXPECT_EQ(d.params.Set("temperature_start", "0.5"), "");
  EXPECT_EQ(d.params.Set("max_episode_steps", "90"), "");
  EXPECT_EQ(d.params.Set("convergence_window", "7"), "");
  EXPECT_EQ(d.params.Set("reward", "discrete"), "");
  EXPECT_EQ(d.options.mdp.step, 3);
  EXPECT_EQ(d.options.mdp.reward.collision_penalty, 50.0);
  EXPECT_EQ(d.options.mdp.reward.base, BaseReward::kDiscrete);
  EXPECT_EQ(d.options.mdp.field.repulsive_gain, 2.0);
  const ExplorationOptions& x = d.options.episodes.exploration;
  EXPECT_EQ(x.kind, ExplorationOptions::Kind::kBoltzmann);
  EXPECT_EQ(x.epsilon.shape, Schedule::Shape::kLinear) << "schedule sets both shapes";
  EXPECT_EQ(x.temperature.shape, Schedule::Shape::kLinear);
  EXPECT_EQ(x.temperature.start, 0.5);
  EXPECT_EQ(d.options.episodes.max_episode_steps, 90);
  EXPECT_EQ(d.options.convergence.window, 7);
}

// Records and experiment files hold these texts: each reads back as it was written.
TEST(LatticeLearnerOptions, ChoicesAreRecordedAsTheyWereWritten) {
  Declared d;
  const auto defaults = d.params.Values();
  EXPECT_EQ(defaults.at("potential_field"), "off");
  EXPECT_EQ(defaults.at("reward"), "progress");
  EXPECT_EQ(defaults.at("exploration"), "epsilon-greedy");
  EXPECT_EQ(defaults.at("schedule"), "exponential");
  EXPECT_EQ(defaults.at("epsilon_start"), "0");
  for (const std::string& text : FieldUseChoices()) {
    ASSERT_EQ(d.params.Set("potential_field", text), "") << text;
    EXPECT_EQ(d.params.Values().at("potential_field"), text);
  }
  ASSERT_EQ(d.params.Set("potential_field", "on"), "");
  EXPECT_TRUE(d.options.mdp.field_use.reward && d.options.mdp.field_use.init);
  EXPECT_FALSE(d.options.mdp.field_use.shaping);
  d.options.mdp.field_use.shaping = true;  // set in code: the record follows the field
  EXPECT_EQ(d.params.Values().at("potential_field"), "reward+shaping+init");
  const std::string bad = d.params.Set("potential_field", "maybe");
  EXPECT_NE(bad.find("expects one of: off, on, reward"), std::string::npos) << bad;
  EXPECT_NE(d.params.Set("schedule", "cosine"), "");
  EXPECT_NE(d.params.Set("exploration", "greedy"), "");
}

TEST(LatticeLearnerOptions, FieldUsesThatWouldChangeNothingAreInvalid) {
  LatticeLearnerOptions o;
  EXPECT_EQ(o.Validate(), "");
  o.mdp.field.attractive_gain = o.mdp.field.repulsive_gain = 0.0;
  EXPECT_EQ(o.Validate(), "") << "no use of the field, no need of one";
  o.mdp.field_use.shaping = true;
  EXPECT_NE(o.Validate().find("field_attractive_gain and field_repulsive_gain"), std::string::npos);
  o.mdp.field.attractive_gain = 1.0;
  EXPECT_EQ(o.Validate(), "");
  o.mdp.shaping_gain = 0.0;
  EXPECT_NE(o.Validate().find("field_shaping_gain"), std::string::npos) << o.Validate();
}

TEST(LatticeLearnerOptions, TheStructsOwnChecksAreCombined) {
  LatticeLearnerOptions o;
  o.mdp.actions = 6;
  EXPECT_NE(o.Validate().find("actions"), std::string::npos);
  o = LatticeLearnerOptions{};
  o.episodes.max_episode_steps = -1;
  EXPECT_NE(o.Validate().find("max_episode_steps"), std::string::npos);
  o = LatticeLearnerOptions{};
  o.convergence.window = 0;
  EXPECT_NE(o.Validate(), "");
  o = LatticeLearnerOptions{};
  o.episodes.exploration.temperature.shape = Schedule::Shape::kConstant;
  EXPECT_NE(o.Validate().find("schedule"), std::string::npos);
}

TEST(FieldUse, NamesAndParsesEveryCombination) {
  for (const std::string& text : FieldUseChoices()) {
    FieldUse use;
    ASSERT_TRUE(ParseFieldUse(text, &use)) << text;
    FieldUse again;
    ASSERT_TRUE(ParseFieldUse(FieldUseName(use), &again));
    EXPECT_EQ(again.reward, use.reward);
    EXPECT_EQ(again.shaping, use.shaping);
    EXPECT_EQ(again.init, use.init);
  }
  FieldUse use;
  EXPECT_FALSE(ParseFieldUse("init+reward", &use));
  EXPECT_EQ(FieldUseName(FieldUse{true, false, true}), "on");
}

}  // namespace
}  // namespace planbench::learners
