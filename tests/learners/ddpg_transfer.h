#pragma once
// What the tests of ddpg's training across scenes (Method::Train) share: small generated scenes
// of one size, and the rollout of a saved policy with its trajectory.

#include <string>
#include <vector>

#include "learners/ddpg/ddpg_agent.h"
#include "learners/ddpg/ddpg_file.h"
#include "maps/generator.h"
#include "maps/scene.h"

namespace planbench::testing {

/// A generated 50 x 50 scene with two boxes and a circle, start (5, 5), goal (45, 45): the
/// observation's distance over the bounds diagonal means the same on each of them, so a policy
/// trained on some can drive the others.
struct Generated {
  maps::Scene scene;
  geometry::Problem problem;
  explicit Generated(uint64_t seed) {
    maps::RandomSceneOptions o;
    o.width = o.height = 50;
    o.robot = {2.0, 8.0, 10.0};
    o.num_boxes = 2;
    o.num_circles = 1;
    o.min_size = 5;
    o.max_size = 15;
    o.goal = {45, 45};
    scene = maps::GenerateRandomScene(seed, o);
    problem = scene.MakeProblem(scene.BuildWorld());
  }
};

/// The noise-free rollout of the policy saved in `file` (ddpg's default options) on
/// `problem`, with its trajectory whether or not it reaches the goal (Solve returns a path only
/// when it does).
inline learners::DriveRollout RolloutOfPolicy(const std::string& file,
                                              const geometry::Problem& problem) {
  learners::DdpgOptions options;
  learners::DriveEnv env(problem, options.env);
  learners::DdpgAgent agent(env, options, 1);
  learners::DdpgFile expected;
  expected.observation = env.ObservationLayout();
  expected.actor = learners::nn::MlpShape{env.observation_size(), options.hidden, 2}.ToString();
  expected.critic =
      learners::nn::MlpShape{env.observation_size() + 2, options.hidden, 1}.ToString();
  expected.critics = 2;
  const learners::DdpgFile f = learners::LoadDdpgFile(file, expected);
  using V = learners::DdpgAgent::Vector;
  auto vec = [](const std::vector<float>& v) {
    return V(Eigen::Map<const V>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  agent.LoadParameters(vec(f.actor_parameters), vec(f.critic1_parameters),
                       vec(f.critic2_parameters));
  return agent.Rollout();
}

}  // namespace planbench::testing
