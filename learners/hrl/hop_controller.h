#pragma once
/// The low level of `hrl-ddpg` (issue 11): one goal-conditioned ddpg actor that drives the
/// differential-drive robot from any pose to a nearby waypoint (a hop of one or a few lattice
/// spacings) with continuous wheel speeds, through the exact arcs of geometry/diff_drive.h.
///
/// It is trained once, on random short hops in the free space of generated scenes
/// (TrainHopController, `planbench train-controller`) or of an experiment's train scenes
/// (HrlDdpgMethod::Train), saved as a `planbench-hop-controller/1`
/// file and reused unchanged on every scene: its observation holds nothing of the scene but
/// the range rays (the waypoint's distance over a fixed hop scale, not over the scene's
/// diagonal; Euclidean bearing and heading error, no distance field). The file committed at
/// experiments/controllers/hrl-ddpg.controller is embedded in the binary at build time
/// (BuiltinHopController).
///
/// It lives in learners/hrl with the high level it serves: hrl uses ddpg's agent
/// (learners/ddpg) one way, and nothing of learners/ddpg includes hrl.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "learners/common/lattice_learning.h"
#include "learners/ddpg/ddpg_agent.h"
#include "learners/hrl/waypoint_controller.h"
#include "learners/nn/mlp.h"
#include "maps/generator.h"
#include "method/budget.h"

namespace planbench::learners {

/// The first line of a hop controller file.
inline constexpr const char* kHopControllerFormat = "planbench-hop-controller/1";

/// The agent's settings for hops where they differ from ddpg's (learners/README.md, "The hop
/// controller"): a smaller jitter cost (every hop starts from rest) and a shorter warm-up.
DdpgOptions HopAgentDefaults();

/// The generated scenes hops are drawn in: maps::GenerateRandomScene's defaults (200 x 200, the
/// paper's robot, spacing 5, obstacles of 10-50) with 14 boxes and 8 circles instead of 6 and 3,
/// so that more hops pass close to obstacles, where a sloppy arc collides.
maps::RandomSceneOptions HopTrainingScenes();

/// Everything that defines a controller's training, with its defaults (learners/README.md,
/// "The hop controller", says why).
struct HopTrainingOptions {
  /// The agent (DdpgAgent, TD3 refinements as they are) and its environment. Training sets
  /// env.distance to euclidean and env.distance_scale to hop_scale (the observation that
  /// transfers); env.max_episode_steps is replaced by each hop's own limit (HopMaxSteps).
  DdpgOptions ddpg = HopAgentDefaults();
  /// The generated scenes the hops are drawn in (maps::GenerateRandomScene): the robot, the
  /// lattice spacing and the obstacles' counts and sizes.
  maps::RandomSceneOptions scenes = HopTrainingScenes();
  /// Seeds of the training scenes (recorded in the file).
  std::vector<uint64_t> train_scene_seeds{1, 2, 3, 4, 5, 6, 7, 8};
  /// Seeds of the held-out scenes whose fixed hops decide when training stops (never trained
  /// on).
  std::vector<uint64_t> held_out_scene_seeds{101, 102, 103, 104};
  /// Hop lengths in lattice spacings: the waypoint lies at one of these times one of the 8
  /// compass directions from the start's lattice point, the offsets the high level chooses
  /// under step 1 and step 3 (so one controller serves M1-M6).
  std::vector<int> hop_spacings{1, 3};
  /// World units that normalise the waypoint's distance in the observation: the longest
  /// axis-aligned hop (3 spacings of 5), a property of the hops, not of any scene.
  double hop_scale = 15.0;
  /// Arrival: the robot's centre within this many world units of the waypoint.
  double tolerance = 1.25;
  /// A hop's step limit is max_steps_factor times the steps a straight full-speed drive of its
  /// length needs, plus max_steps_slack (turning in place first).
  double max_steps_factor = 3.0;
  long max_steps_slack = 6;
  /// Fixed held-out hops (over held_out_scene_seeds) evaluated every eval_interval episodes.
  int held_out_hops = 500;
  long eval_interval = 500;
  /// Training stops (kExact) once the held-out success rate reaches this.
  double success_threshold = 0.99;
  /// The most training episodes (hops); the deadline is the other limit.
  long max_episodes = 1000000;

  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
  /// The environment options a controller trained with these options drives with.
  DriveEnvOptions EnvOptions() const;
};

/// One hop: a start pose and a waypoint, with its step limit.
struct HopTask {
  geometry::Pose2 from;
  geometry::Vec2 waypoint;
  long max_steps = 0;
};

/// The step limit of a hop of `length` world units (HopTrainingOptions::max_steps_factor).
long HopMaxSteps(const HopTrainingOptions& options, const geometry::Robot& robot, double length);

/// `count` random hops in `problem`'s free space, reproducible from `seed`: a valid start near
/// a random lattice point (half within options.tolerance of it with any heading; 40 % exactly
/// on a point whose disc touches the bounds and 10 % exactly on any point, with a compass
/// heading), a waypoint at a lattice offset of options.hop_spacings in one of the 8 compass
/// directions from that point, valid and joined to the start by a collision-free straight
/// segment (World::IsMotionValid). Fewer when the scene has too little free space (after 100
/// draws per hop).
std::vector<HopTask> SampleHops(const geometry::Problem& problem, const HopTrainingOptions& options,
                                int count, uint64_t seed);

/// What a controller file holds (the header's keys, then the actor's float parameters).
struct HopControllerFile {
  std::string observation;  ///< DriveEnvOptions::ObservationLayout() of the controller's env
  std::string actor;        ///< MlpShape::ToString(), e.g. 23-64-64-2
  double dt = 0.5;
  int rays = 16;
  double ray_range = 50.0;
  double hop_scale = 15.0;
  double tolerance = 1.25;  ///< the arrival tolerance it was trained and evaluated with
  std::vector<uint64_t> train_scene_seeds, held_out_scene_seeds;
  /// The names of the given scenes it was trained on, joined by '+' (TrainHopController on
  /// problems: an experiment's train scenes); empty for generated training scenes, whose
  /// train_scene_seeds say it (the key is then not written, so such files stay as they were).
  std::string train_scenes;
  double train_s = 0.0;
  long episodes = 0;
  double held_out_success = 0.0;  ///< of the last held-out evaluation
  int held_out_hops = 0;
  std::vector<float> actor_parameters;
};

/// The goal-conditioned ddpg controller: a noise-free actor. Holds no episode state (each
/// Drive keeps its environment on the stack), so Drive may run on several threads at once.
class DdpgWaypointController : public WaypointController {
 public:
  /// Builds the actor from `file` (its parameters' count must match its actor shape);
  /// `source` names where it came from, for Describe().
  DdpgWaypointController(HopControllerFile file, std::string source);

  /// Observe (DriveEnv with the waypoint as goal, Euclidean distance over hop_scale), act
  /// with the actor, step through the exact arc; a colliding arc is not driven (kCollision).
  HopResult Drive(const geometry::Problem& problem, const geometry::Pose2& from,
                  const geometry::Vec2& waypoint, double tolerance, long max_steps,
                  geometry::Path* trace) const override;
  double dt() const override { return file_.dt; }
  std::string Describe() const override;

  const HopControllerFile& file() const { return file_; }
  /// The environment options Drive uses.
  const DriveEnvOptions& env_options() const { return env_; }
  /// Writes the controller to `path`; throws method::SystemError when it cannot.
  void Save(const std::string& path) const;

 private:
  HopControllerFile file_;
  std::string source_;
  DriveEnvOptions env_;
  nn::Mlp<float> actor_;
};

/// Reads a controller file and checks its observation layout and actor shape against the
/// default options' (HopTrainingOptions{}): a file of another shape or layout is refused with
/// method::ConfigError (FILE:LINE) naming both.
std::unique_ptr<DdpgWaypointController> LoadHopController(const std::string& file);

/// The controller embedded in the binary at build time from
/// experiments/controllers/hrl-ddpg.controller (the `controller=builtin` of hrl-ddpg).
std::unique_ptr<DdpgWaypointController> BuiltinHopController();

/// What a training run did.
struct HopTrainingResult {
  /// kExact: the held-out success rate reached the threshold; kTimeout: the deadline or
  /// max_episodes came first (the controller of the best held-out evaluation is kept).
  method::Status status = method::Status::kCrash;
  double train_s = 0.0;
  long episodes = 0;
  long env_steps = 0;
  int evaluations = 0;
  double held_out_success = 0.0;  ///< of the controller kept
  int held_out_hops = 0;
  std::string note;
  /// The trained controller (also written to save_path when one was given).
  std::unique_ptr<DdpgWaypointController> controller;
};

/// Trains a controller with ddpg on random hops in the free space of `problems` (SampleHops'
/// draws; each hop in a problem chosen uniformly) until the success rate on the fixed held-out
/// hops of the generated scenes options.held_out_scene_seeds reaches options.success_threshold,
/// `deadline` or options.max_episodes; every random stream from `seed`. The held-out hops are
/// never the given problems' (an experiment's test scenes stay unseen). options.scenes and
/// train_scene_seeds are not used; the file records the problems' names (train_scenes).
/// Writes the controller to `save_path` unless it is empty. Throws method::ConfigError on
/// invalid options (Validate) or no problems.
HopTrainingResult TrainHopController(const std::vector<const geometry::Problem*>& problems,
                                     const HopTrainingOptions& options, uint64_t seed,
                                     Clock::time_point deadline, const std::string& save_path);

/// The same on generated training scenes, options.train_scene_seeds with options.scenes (the
/// built-in controller's command): their problems go to the overload above, and the file
/// records the seeds instead of names. Throws method::ConfigError also on scenes that cannot
/// be generated.
HopTrainingResult TrainHopController(const HopTrainingOptions& options, uint64_t seed,
                                     Clock::time_point deadline, const std::string& save_path);

}  // namespace planbench::learners
