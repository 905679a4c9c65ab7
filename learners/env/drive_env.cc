#include "learners/env/drive_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/world.h"

namespace planbench::learners {

using geometry::Pose2;
using geometry::Vec2;
using method::AtLeast;

void DriveEnvOptions::Declare(method::ParamSet& p) {
  p.Declare("dt", &dt, "seconds a control is held (0.5: a full-speed step is one lattice spacing)",
            method::Within(1e-3, 10.0));
  p.Declare("max_episode_steps", &max_episode_steps, "steps before an episode is cut",
            method::LongWithin(1, 1000000));
  p.Declare("rays", &rays, "range readings around the heading (observation)",
            method::IntWithin(0, 360));
  p.Declare("ray_range", &ray_range, "range of the readings, world units from the centre",
            method::Above(0.0));
  p.DeclareChoice("distance", &distance,
                  "what the progress reward measures: geodesic (Dijkstra on the scene's lattice, "
                  "interpolated) | euclidean",
                  {{"geodesic", DistanceKind::kGeodesic}, {"euclidean", DistanceKind::kEuclidean}});
  p.Declare("distance_scale", &distance_scale,
            "world units that normalise the observation's distance (0 = the scene's bounds "
            "diagonal, the same on scenes of one size; a fixed scale transfers across sizes)",
            AtLeast(0.0));
  p.Declare("wall_margin", &wall_margin,
            "geodesic distance: a lattice move into a point of robot clearance c < margin costs "
            "up to twice its length, 1 + (1 - c / margin), so descent keeps off walls (0 = off)",
            AtLeast(0.0));
  p.Declare("progress_gain", &progress_gain, "reward per lattice spacing of decrease of distance");
  p.Declare("step_cost", &step_cost, "cost of every step");
  p.Declare("collision_penalty", &collision_penalty,
            "penalty of a colliding step (the episode fails)");
  p.Declare("goal_reward", &goal_reward, "reward on reaching the goal region");
  p.Declare("turn_cost", &turn_cost, "cost per radian the heading turns in a step (smoothness)",
            AtLeast(0.0));
  p.Declare("reverse_cost", &reverse_cost,
            "cost per lattice spacing driven backwards (1 cancels a reverse move's progress)",
            AtLeast(0.0));
  p.Declare("action_change_cost", &action_change_cost,
            "cost per unit change of the normalised wheel speeds between steps (smoothness)",
            AtLeast(0.0));
  p.Declare("discount", &discount, "gamma in [0, 1)", method::WithinOpen(0.0, 1.0));
  p.DeclareChoice("potential_field", &field_use,
                  "uses of the potential field U (Eq. 24-25): off | reward (r += j U) | shaping "
                  "(gamma Phi(s') - Phi(s), Phi = -shaping_gain U) | reward+shaping",
                  {{"off", DriveFieldUse::kOff},
                   {"reward", DriveFieldUse::kReward},
                   {"shaping", DriveFieldUse::kShaping},
                   {"reward+shaping", DriveFieldUse::kRewardShaping}});
  p.Declare("field_attractive_gain", &field.attractive_gain,
            "k of Eq. 24, U_att = k/2 (|X - X_g| / bounds diagonal)^2", AtLeast(0.0));
  p.Declare("field_repulsive_gain", &field.repulsive_gain,
            "eta of the repulsive term eta/2 (1/rho - 1/rho0)^2 near obstacles (0 = off)",
            AtLeast(0.0));
  p.Declare("field_repulsive_range", &field.repulsive_range,
            "rho0: clearance (lattice units) below which the repulsive term acts", AtLeast(0.5));
  p.Declare("field_reward_gain", &field_reward_gain,
            "j of Eq. 25: r += j U(X') (negative attracts)");
  p.Declare("field_shaping_gain", &field_shaping_gain, "shaping potential Phi = -gain U");
}

std::string DriveEnvOptions::Validate() const {
  if (!(dt > 0 && std::isfinite(dt))) return "dt must be > 0";
  if (max_episode_steps < 1) return "max_episode_steps must be >= 1";
  if (rays < 0) return "rays must be >= 0";
  if (!(ray_range > 0 && std::isfinite(ray_range))) return "ray_range must be > 0";
  if (!(distance_scale >= 0 && std::isfinite(distance_scale))) {
    return "distance_scale must be >= 0";
  }
  if (!(discount >= 0 && discount < 1)) return "discount must be in [0, 1)";
  if (!(turn_cost >= 0)) return "turn_cost must be >= 0";
  if (!(reverse_cost >= 0)) return "reverse_cost must be >= 0";
  if (!(action_change_cost >= 0)) return "action_change_cost must be >= 0";
  for (const double v : {progress_gain, step_cost, collision_penalty, goal_reward,
                         field_reward_gain, field_shaping_gain}) {
    if (!std::isfinite(v)) return "rewards must be finite";
  }
  if (field_use != DriveFieldUse::kOff) return field.Validate();
  return "";
}

DriveEnv::DriveEnv(const geometry::Problem& problem, DriveEnvOptions options)
    : problem_(problem),
      options_(options),
      model_(problem.robot.wheel_base),
      distance_(problem, options.distance, options.wall_margin) {
  const auto& b = problem.world->bounds();
  diagonal_ =
      options_.distance_scale > 0 ? options_.distance_scale : std::hypot(b.width(), b.height());
  if (options_.field_use != DriveFieldUse::kOff) {
    field_ = std::make_unique<PotentialField>(problem, options_.field);
  }
  for (int k = 0; k < options_.rays; ++k) {
    ray_offsets_.push_back(2.0 * geometry::kPi * k / options_.rays);
  }
  angles_.resize(options_.rays);
  ranges_.resize(options_.rays);
  start_ = problem.start;
  goal_ = problem.goal;
  tolerance_ = problem.goal_tolerance;
  max_steps_ = options_.max_episode_steps;
  Reset();
}

void DriveEnv::Reset() {
  pose_ = start_;
  last_ = {};
  steps_ = 0;
}

void DriveEnv::SetEpisode(const Pose2& start, const Vec2& goal, double tolerance, long max_steps) {
  if (options_.distance != DistanceKind::kEuclidean &&
      (goal.x != problem_.goal.x || goal.y != problem_.goal.y)) {
    throw std::invalid_argument("DriveEnv::SetEpisode: another goal needs distance=euclidean");
  }
  start_ = start;
  goal_ = goal;
  tolerance_ = tolerance;
  max_steps_ = max_steps;
  Reset();
}

double DriveEnv::DistanceAt(const Vec2& p) const {
  return options_.distance == DistanceKind::kEuclidean ? geometry::Distance(p, goal_)
                                                       : distance_.At(p);
}

double DriveEnv::Potential(const Vec2& p) const { return field_ ? field_->U(p) : 0.0; }

DriveStep DriveEnv::Step(const double action[2], geometry::Path* trace) {
  const double vmax = problem_.robot.max_wheel_speed;
  const geometry::WheelSpeeds u{vmax * std::clamp(action[0], -1.0, 1.0),
                                vmax * std::clamp(action[1], -1.0, 1.0)};
  DriveStep step;
  step.reward = -options_.step_cost -
                options_.action_change_cost *
                    (std::abs(u.left - last_.left) + std::abs(u.right - last_.right)) / vmax;
  last_ = u;
  ++steps_;
  const geometry::World& world = *problem_.world;
  double t = options_.dt;
  // Does the arc enter the goal region? Only when the goal is within the arc's length; then the
  // first of 16 sample times inside, refined by bisection to the entry time.
  bool goal = false;
  const double arc_length = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * t;
  if (geometry::Distance(pose_.position(), goal_) <= tolerance_ + arc_length) {
    constexpr int kSamples = 16;
    double prev = 0.0;
    for (int k = 1; k <= kSamples && !goal; ++k) {
      const double tk = t * k / kSamples;
      if (InGoal(model_.Propagate(pose_, u, tk))) {
        double lo = prev, hi = tk;
        for (int i = 0; i < 40; ++i) {
          const double mid = 0.5 * (lo + hi);
          (InGoal(model_.Propagate(pose_, u, mid)) ? hi : lo) = mid;
        }
        t = hi;
        goal = true;
      }
      prev = tk;
    }
  }
  if (!world.IsArcValid(pose_, u, t, model_)) {
    // The paper's rule: the episode fails, the robot is returned to the start (Reset).
    step.reward -= options_.collision_penalty;
    if (field_ && (options_.field_use == DriveFieldUse::kShaping ||
                   options_.field_use == DriveFieldUse::kRewardShaping)) {
      step.reward += options_.field_shaping_gain * Potential(pose_.position());  // 0 - Phi(s)
    }
    step.outcome = DriveOutcome::kCollision;
    return step;
  }
  const Pose2 next = model_.Propagate(pose_, u, t);
  step.length = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * t;
  step.turning = std::abs(model_.AngularSpeed(u) * t);
  if (trace != nullptr) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(step.length / kTraceSpacing)));
    for (int k = 1; k < pieces; ++k) trace->push_back(model_.Propagate(pose_, u, t * k / pieces));
    trace->push_back(next);
  }
  step.reward += options_.progress_gain *
                 (DistanceAt(pose_.position()) - DistanceAt(next.position())) /
                 problem_.lattice_spacing;
  if (field_) {
    const bool reward = options_.field_use == DriveFieldUse::kReward ||
                        options_.field_use == DriveFieldUse::kRewardShaping;
    const bool shaping = options_.field_use == DriveFieldUse::kShaping ||
                         options_.field_use == DriveFieldUse::kRewardShaping;
    const double u_next = Potential(next.position());
    if (reward) step.reward += options_.field_reward_gain * u_next;
    if (shaping) {
      const double phi = -options_.field_shaping_gain * Potential(pose_.position());
      const double phi_next = goal ? 0.0 : -options_.field_shaping_gain * u_next;
      step.reward += options_.discount * phi_next - phi;
    }
  }
  step.reward -= options_.turn_cost * step.turning;
  const double v = geometry::DiffDriveModel::LinearSpeed(u);
  if (v < 0.0) step.reward += options_.reverse_cost * v * t / problem_.lattice_spacing;
  pose_ = next;
  if (goal) {
    step.reward += options_.goal_reward;
    step.outcome = DriveOutcome::kGoal;
  } else if (steps_ >= max_steps_) {
    step.outcome = DriveOutcome::kTimeLimit;
  }
  return step;
}

void DriveEnv::Observe(float* out) const {
  const Vec2 p = pose_.position();
  const double dx = goal_.x - p.x, dy = goal_.y - p.y;
  const double bearing = std::atan2(dy, dx) - pose_.theta;
  // Euclidean: D falls fastest straight at the goal (the bearing; no field to differentiate).
  const double descent = options_.distance == DistanceKind::kEuclidean
                             ? std::atan2(dy, dx)
                             : distance_.DescentDirection(p);
  const double error = descent - pose_.theta;
  const double vmax = problem_.robot.max_wheel_speed;
  out[0] = static_cast<float>(DistanceAt(p) / diagonal_);
  out[1] = static_cast<float>(std::sin(bearing));
  out[2] = static_cast<float>(std::cos(bearing));
  out[3] = static_cast<float>(std::sin(error));
  out[4] = static_cast<float>(std::cos(error));
  out[5] = static_cast<float>(last_.left / vmax);
  out[6] = static_cast<float>(last_.right / vmax);
  if (options_.rays == 0) return;
  for (int k = 0; k < options_.rays; ++k) angles_[k] = pose_.theta + ray_offsets_[k];
  problem_.world->RayFan(p, angles_.data(), options_.rays, options_.ray_range, ranges_.data());
  for (int k = 0; k < options_.rays; ++k) {
    out[DriveEnvOptions::kObservationHead + k] =
        static_cast<float>(ranges_[k] / options_.ray_range);
  }
}

std::string DriveEnvOptions::ObservationLayout() const {
  // A fixed scale is part of the layout ("distance:euclidean/15"): a network trained on one
  // scale reads distances of another wrongly.
  const std::string scale =
      distance_scale > 0 ? "/" + method::FormatNumber(distance_scale) : std::string();
  return std::string("distance:") + ToString(distance) + scale +
         ",bearing:2,heading_error:2,wheels:2,rays:" + std::to_string(rays) + "@" +
         method::FormatNumber(ray_range);
}

}  // namespace planbench::learners
