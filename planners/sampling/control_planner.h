#pragma once
/// OMPL's control-based planners with the robot's differential-drive kinematics: SST (Li,
/// Littlefield & Bekris, "Asymptotically optimal sampling-based kinodynamic planning", IJRR
/// 35(5), 2016) and kinodynamic RRT (LaValle & Kuffner, "Randomized kinodynamic planning",
/// IJRR 20(5), 2001).

#include <string>

#include "geometry/method.h"

namespace planbench::planners {

/// Which control-based planner.
enum class ControlPlanner { kSst, kRrt };

/// A control-based OMPL planner as a Method. States are SE(2) poses (centres bounded as for the
/// geometric planners), controls the two wheel speeds in [-max_wheel_speed, max_wheel_speed],
/// held for a whole number of propagation steps. The state propagator is the exact arc of
/// geometry::DiffDriveModel, and every step's swept arc is checked with World::IsArcValid (OMPL
/// itself checks only the states between steps). The returned path is the trajectory sampled at
/// every control step and at least every world unit of arc, each chord re-checked, so every pair
/// of consecutive poses is one arc of the model. SST minimises the trajectory's arc length
/// (exactly: the state carries an odometer).
class OmplControlMethod : public geometry::Method {
 public:
  explicit OmplControlMethod(ControlPlanner planner);
  std::string name() const override { return planner_ == ControlPlanner::kSst ? "sst" : "krrt"; }
  geometry::Capabilities capabilities() const override;
  geometry::MethodResult Solve(const geometry::Problem& problem, const geometry::Budget& budget,
                               uint64_t seed) override;

 private:
  ControlPlanner planner_;
  double step_ = 0.2;  ///< propagation step, seconds
  int min_steps_ = 1;
  // 5, 7 and 10 were swept on P1-P3 (10 seeds, 1 s): lengths alike, 7 gave SST its fastest
  // first solutions.
  int max_steps_ = 7;
  // SST's radii are in robot radii: OMPL's defaults (0.2 and 0.1 state-space units) mean nothing
  // in a 200-unit world. These defaults and the goal bias were the best of a sweep on P1-P3
  // (10 seeds, 1 s): every run solved; larger radii failed to solve within the budget.
  double goal_bias_ = 0.1;
  double selection_radius_ = 1.0;    ///< SST, robot radii
  double pruning_radius_ = 0.5;      ///< SST, robot radii
  int control_samples_ = 10;         ///< kinodynamic RRT: controls tried per extension
  bool intermediate_states_ = true;  ///< kinodynamic RRT: every step's state joins the tree
  bool stop_on_first_solution_ = false;
};

}  // namespace planbench::planners
