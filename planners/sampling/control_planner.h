#pragma once
/// OMPL's control-based planners with the robot's differential-drive kinematics: SST (Li,
/// Littlefield & Bekris, "Asymptotically optimal sampling-based kinodynamic planning", IJRR
/// 35(5), 2016) and kinodynamic RRT (LaValle & Kuffner, "Randomized kinodynamic planning",
/// IJRR 20(5), 2001).

#include <string>

#include "method/method.h"

namespace planbench::planners {

/// Which control-based planner.
enum class ControlPlanner { kSst, kRrt };

/// Options of the control-based planners: the one place of their settings and defaults. Each
/// planner declares (and the run record lists) only the fields it uses.
struct ControlPlannerOptions {
  double step = 0.2;  ///< propagation step, seconds
  int min_steps = 1;  ///< fewest steps a control is held
  // 5, 7 and 10 were swept on P1-P3 (10 seeds, 1 s): lengths alike, 7 gave SST its fastest
  // first solutions.
  int max_steps = 7;  ///< most steps a control is held, at least min_steps
  // SST's radii are in robot radii: OMPL's defaults (0.2 and 0.1 state-space units) mean nothing
  // in a 200-unit world. These defaults and the goal bias were the best of a sweep on P1-P3
  // (10 seeds, 1 s): every run solved; larger radii failed to solve within the budget.
  double goal_bias = 0.1;
  double selection_radius = 1.0;        ///< SST, robot radii
  double pruning_radius = 0.5;          ///< SST, robot radii
  int control_samples = 10;             ///< kinodynamic RRT: controls tried per extension
  bool intermediate_states = true;      ///< kinodynamic RRT: every step's state joins the tree
  bool stop_on_first_solution = false;  ///< SST
  /// What is wrong with the combination, or with a value OMPL would not run as given; "" when
  /// OMPL can run it. (The ranges of single fields are the checks of their declarations.)
  std::string Validate() const;
};

/// A control-based OMPL planner as a Method. States are SE(2) poses (centres bounded as for the
/// geometric planners), controls the two wheel speeds in [-max_wheel_speed, max_wheel_speed],
/// held for a whole number of propagation steps. The state propagator is the exact arc of
/// geometry::DiffDriveModel, and every step's swept arc is checked with World::IsArcValid (OMPL
/// itself checks only the states between steps). The returned path is the trajectory sampled at
/// every control step and at least every world unit of arc, each chord re-checked, so every pair
/// of consecutive poses is one arc of the model. SST minimises the trajectory's arc length
/// (exactly: the state carries an odometer). Solve expects options that Validate() accepted,
/// as the registry checks them before any run.
class OmplControlMethod : public method::Method {
 public:
  explicit OmplControlMethod(ControlPlanner planner);
  std::string name() const override { return planner_ == ControlPlanner::kSst ? "sst" : "krrt"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override { return options_.Validate(); }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  ControlPlanner planner_;
  ControlPlannerOptions options_;
};

}  // namespace planbench::planners
