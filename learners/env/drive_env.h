#pragma once
/// The continuous differential-drive environment of `ddpg` (and the low level of `hrl-ddpg`):
/// the robot of the scene driven by wheel speeds through the exact arcs of geometry/diff_drive.h
/// in the FCL world, with range sensing (World::RayFan), the progress reward on a distance
/// field (distance_field.h) and, optionally, the potential field of the lattice learners.
///
/// One step: the action (v_l, v_r), each in [-max_wheel_speed, max_wheel_speed], is held for
/// `dt` seconds. The swept arc is checked with World::IsArcValid; a colliding arc fails the
/// episode and the robot returns to the start (the paper's rule). An arc that enters the goal
/// region ends the episode there (the step is cut at the entry time). An episode is cut after
/// `max_episode_steps` steps (not terminal: a learner bootstraps through it).

#include <memory>
#include <string>
#include <vector>

#include "geometry/diff_drive.h"
#include "geometry/pose.h"
#include "geometry/problem.h"
#include "learners/env/distance_field.h"
#include "learners/env/potential_field.h"
#include "method/params.h"

namespace planbench::learners {

/// Uses of the potential field in the continuous environment (the lattice's init has no
/// counterpart: there is no table to seed).
enum class DriveFieldUse { kOff, kReward, kShaping, kRewardShaping };

/// Everything that defines the environment, with its defaults (learners/README.md says why).
struct DriveEnvOptions {
  /// Seconds a control is held. 0.5: a full-speed step of the paper's robot (10 px/s) is 5 px,
  /// one lattice spacing, so the continuous learner acts about as often per distance as the
  /// lattice learners at step 1 and the geodesic field changes by about one sample a step.
  double dt = 0.5;
  long max_episode_steps = 400;  ///< steps before an episode is cut (P1's path is ~80)
  int rays = 16;                 ///< range readings, evenly spaced around the heading
  double ray_range = 50.0;       ///< world units from the robot's centre
  DistanceKind distance = DistanceKind::kGeodesic;  ///< what the progress term measures
  /// World units that normalise the distance in the observation; 0 = the scene's bounds
  /// diagonal. The diagonal is the same on every scene of one size (generated scenes of the
  /// default options: all 200 x 200), so a policy transfers among them unchanged; a fixed scale
  /// transfers across sizes too (the hop controller uses its hop scale).
  double distance_scale = 0.0;
  /// Geodesic: moves near walls cost more (DistanceField), world units; 0 = shortest distances.
  double wall_margin = 5.0;
  double progress_gain = 1.0;       ///< reward per lattice spacing of decrease of D
  double step_cost = 0.05;          ///< cost of every step (time)
  double collision_penalty = 10.0;  ///< on a colliding step (the episode fails)
  double goal_reward = 10.0;        ///< on reaching the goal region
  double turn_cost = 0.0;           ///< per radian the heading turns (a smoother trajectory)
  /// Per lattice spacing driven backwards: 1 cancels the progress a reverse move can make, so
  /// the robot reverses only to get free (each reversal is a cusp, pi in the total corner).
  double reverse_cost = 0.0;
  /// Per unit of change of the normalised wheel speeds from the last step (|dl| + |dr|, each
  /// wheel in [-1, 1]): jitter costs, a steady turn does not (the observation holds the last
  /// speeds, so the reward stays a function of the observed state and the action).
  double action_change_cost = 0.5;
  double discount = 0.9;  ///< gamma of the learner; the shaping term uses it too
  DriveFieldUse field_use = DriveFieldUse::kOff;
  PotentialFieldOptions field;       ///< the lattice learners' gains, same parameter names
  double field_reward_gain = -0.5;   ///< r += j U(X'), X' the position after the step
  double field_shaping_gain = 10.0;  ///< r += gamma Phi(s') - Phi(s), Phi = -gain U
  /// Registers every field under its parameter name (the field's names as lattice_params.cc).
  void Declare(method::ParamSet& params);
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
  /// The observation layout these options give (DriveEnv::ObservationLayout).
  std::string ObservationLayout() const;
  /// Observation entries before the rays: distance, bearing (sin, cos), heading error (sin,
  /// cos), the last wheel speeds (left, right).
  static constexpr int kObservationHead = 7;
  /// The observation's size: kObservationHead + rays. The one place it is computed: the
  /// environment, the networks' input widths and the file checks all ask it.
  int ObservationSize() const { return kObservationHead + rays; }
};

/// How a step ended.
enum class DriveOutcome { kMoving, kGoal, kCollision, kTimeLimit };

/// One step's account.
struct DriveStep {
  double reward = 0.0;
  DriveOutcome outcome = DriveOutcome::kMoving;
  double length = 0.0;   ///< world units driven (0 on a collision: the arc is not driven)
  double turning = 0.0;  ///< radians the heading turned, in absolute value
  bool done() const { return outcome != DriveOutcome::kMoving; }
  /// Whether a learner must not bootstrap past it (goal or collision; the time limit is not).
  bool terminal() const {
    return outcome == DriveOutcome::kGoal || outcome == DriveOutcome::kCollision;
  }
};

/// The environment. Not thread-safe (it holds the episode's state); the world it reads is.
class DriveEnv {
 public:
  /// Most world units between consecutive points of a trace (CONTRACTS.md, run record).
  static constexpr double kTraceSpacing = 1.0;

  DriveEnv(const geometry::Problem& problem, DriveEnvOptions options);

  /// Starts an episode at the episode's start (the problem's, unless SetEpisode chose
  /// another), wheels at rest.
  void Reset();
  /// Makes later episodes start at `start` and end within `tolerance` of `goal` after at most
  /// `max_steps` steps (the hops of the hop controller), and resets. A goal other than the
  /// problem's needs distance=euclidean (the geodesic field is the problem goal's): throws
  /// std::invalid_argument otherwise.
  void SetEpisode(const geometry::Pose2& start, const geometry::Vec2& goal, double tolerance,
                  long max_steps);
  /// Applies the action, each component in [-1, 1] of max_wheel_speed (clamped), for dt. When
  /// `trace` is given, appends the poses along the driven arc, at most kTraceSpacing apart, the
  /// step's end pose last (nothing on a collision: the arc is not driven).
  DriveStep Step(const double action[2], geometry::Path* trace = nullptr);

  /// Observation size (DriveEnvOptions::ObservationSize).
  int observation_size() const { return options_.ObservationSize(); }
  /// The observation of the current state: D / bounds diagonal (or / distance_scale); sin, cos
  /// of the goal's bearing
  /// in the robot frame; sin, cos of the heading error (descent direction of D minus heading);
  /// the last wheel speeds over max_wheel_speed; each ray's range over ray_range.
  void Observe(float* out) const;
  /// Names the observation's layout, e.g. "distance:geodesic,bearing:2,heading_error:2,
  /// wheels:2,rays:16@50": a saved network is refused by an environment of another layout.
  std::string ObservationLayout() const { return options_.ObservationLayout(); }

  const geometry::Pose2& pose() const { return pose_; }
  long steps() const { return steps_; }
  const geometry::Problem& problem() const { return problem_; }
  const DriveEnvOptions& options() const { return options_; }
  const DistanceField& distance() const { return distance_; }
  const geometry::DiffDriveModel& model() const { return model_; }
  /// Whether the start's lattice point reaches the goal on the geodesic field.
  bool GoalReachable() const { return distance_.Reaches(problem_.start.position()); }
  /// The episode's goal point and start (the problem's unless SetEpisode chose others).
  const geometry::Vec2& goal() const { return goal_; }
  const geometry::Pose2& start() const { return start_; }
  /// D at p: the distance field's, or the Euclidean distance to the episode's goal.
  double DistanceAt(const geometry::Vec2& p) const;

 private:
  double Potential(const geometry::Vec2& p) const;
  bool InGoal(const geometry::Pose2& p) const {
    return geometry::Distance(p.position(), goal_) <= tolerance_;
  }

  const geometry::Problem& problem_;
  DriveEnvOptions options_;
  geometry::DiffDriveModel model_;
  DistanceField distance_;
  std::unique_ptr<PotentialField> field_;
  double diagonal_;  ///< the observation's distance scale
  geometry::Pose2 start_, pose_;
  geometry::Vec2 goal_;
  double tolerance_ = 0.0;
  long max_steps_ = 0;
  geometry::WheelSpeeds last_;
  long steps_ = 0;
  std::vector<double> ray_offsets_;
  mutable std::vector<double> angles_, ranges_;
};

}  // namespace planbench::learners
