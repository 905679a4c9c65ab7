#include "results/experiment_info.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace planbench::results {
namespace {

ExperimentInfo Info() {
  ExperimentInfo info;
  info.name = "gen";
  info.file = "gen.yaml";
  ConfigInfo ddpg;
  ddpg.label = "ddpg-transfer";
  ddpg.method = "ddpg";
  ddpg.family = "learner";
  ddpg.transfers = true;
  ddpg.policy_parameter = "policy";
  ddpg.train_set = "gen-train";
  ConfigInfo astar;
  astar.label = astar.method = "astar";
  astar.family = "grid";
  info.configs = {ddpg, astar};
  info.runs = {{"ddpg-transfer", "q1", 1}, {"astar", "q1", 1}};
  info.train_sets = {{"gen-train", {"near", "far"}, {"generate seed=1", "generate seed=2"}}};
  info.trainings = {{"ddpg-transfer", "gen-train", 1}};
  return info;
}

TEST(ExperimentInfo, TrainSetsTrainingsAndTransfersSurviveTheRoundTrip) {
  const ExperimentInfo back = ExperimentInfoFromJson(ToJson(Info()));
  ASSERT_EQ(back.train_sets.size(), 1u);
  EXPECT_EQ(back.train_sets[0].name, "gen-train");
  EXPECT_EQ(back.train_sets[0].scenes, (std::vector<std::string>{"near", "far"}));
  EXPECT_EQ(back.train_sets[0].sources[1], "generate seed=2");
  ASSERT_EQ(back.trainings.size(), 1u);
  EXPECT_EQ(back.trainings[0].label, "ddpg-transfer");
  EXPECT_EQ(back.trainings[0].scene, "gen-train");
  EXPECT_EQ(back.trainings[0].seed, 1u);
  const ConfigInfo* c = back.Config("ddpg-transfer");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->transfers);
  EXPECT_EQ(c->policy_parameter, "policy");
  EXPECT_EQ(c->train_set, "gen-train");
  EXPECT_FALSE(back.Config("astar")->transfers);
}

TEST(ExperimentInfo, MovingObstaclesSurviveTheRoundTripAndAStaticSceneWritesNoKey) {
  ExperimentInfo info = Info();
  geometry::SceneSpec moving, still;
  moving.name = "D9";
  still.name = "P1";
  geometry::MovingObstacle disc, box;
  disc.shape = geometry::Circle{100, 120, 5};
  disc.velocity = {3, -1};
  disc.bounce = false;
  box.shape = geometry::Box{20, 60, 30, 70};
  box.has_waypoints = true;
  box.waypoints = {{25, 65}, {25, 85}, {40, 85}};
  box.speed = 2.5;
  box.mode = geometry::MoverMode::kOnce;
  moving.moving = {disc, box};
  info.scenes = {moving, still};
  const nlohmann::json j = ToJson(info);
  EXPECT_FALSE(j["scenes"][1].contains("moving"));
  const ExperimentInfo back = ExperimentInfoFromJson(j);
  ASSERT_EQ(back.scenes[0].moving.size(), 2u);
  const auto& d = back.scenes[0].moving[0];
  EXPECT_FALSE(d.has_waypoints);
  EXPECT_DOUBLE_EQ(d.velocity.x, 3);
  EXPECT_DOUBLE_EQ(d.velocity.y, -1);
  EXPECT_FALSE(d.bounce);
  EXPECT_DOUBLE_EQ(std::get<geometry::Circle>(d.shape).r, 5);
  const auto& b = back.scenes[0].moving[1];
  EXPECT_TRUE(b.has_waypoints);
  ASSERT_EQ(b.waypoints.size(), 3u);
  EXPECT_DOUBLE_EQ(b.waypoints[2].x, 40);
  EXPECT_DOUBLE_EQ(b.speed, 2.5);
  EXPECT_EQ(b.mode, geometry::MoverMode::kOnce);
  EXPECT_TRUE(back.scenes[1].moving.empty());
}

TEST(ExperimentInfo, AnExperimentWithoutTrainScenesWritesNoneOfTheirKeys) {
  ExperimentInfo info = Info();
  info.train_sets.clear();
  info.trainings.clear();
  info.configs.pop_back();
  info.configs[0] = ConfigInfo{};
  info.configs[0].label = info.configs[0].method = "astar";
  const nlohmann::json j = ToJson(info);
  // Older experiment.json files, and the merge hash of their shards, stay as they were.
  EXPECT_FALSE(j.contains("train_sets"));
  EXPECT_FALSE(j.contains("trainings"));
  EXPECT_FALSE(j["configs"][0].contains("transfers"));
  EXPECT_FALSE(j["configs"][0].contains("policy_parameter"));
  EXPECT_TRUE(ExperimentInfoFromJson(j).train_sets.empty());
}

}  // namespace
}  // namespace planbench::results
