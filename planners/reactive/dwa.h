#pragma once
/// The Dynamic Window Approach (Fox, Burgard & Thrun, "The Dynamic Window Approach to Collision
/// Avoidance", IEEE Robotics & Automation Magazine 4(1), 1997): the classical reactive baseline
/// of BARN, MRPB and Arena, acting every control step.

#include <memory>
#include <string>
#include <vector>

#include "geometry/diff_drive.h"
#include "method/method.h"

namespace planbench::geometry {
class World;
}

namespace planbench::planners {

/// How dwa scores a candidate's heading.
enum class DwaHeading {
  /// Toward a point a few lattice cells down the geodesic distance field from the arc's end
  /// (Dijkstra from the goal on the scene's lattice), so that a wall between the robot and the
  /// goal does not trap it where the straight-line heading would.
  kGeodesic,
  kGoal,  ///< the original's: toward the goal in a straight line
};

/// Options of dwa: the one place of its settings and defaults.
struct DwaOptions {
  DwaHeading heading = DwaHeading::kGeodesic;
  double max_accel = 20.0;      ///< |dv/dt| bound, world units / s^2 (the window's width in v)
  double max_rot_accel = 10.0;  ///< |domega/dt| bound, rad / s^2 (the window's width in omega)
  int v_samples = 9;            ///< linear speeds sampled across the window
  int omega_samples = 21;       ///< angular speeds sampled across the window
  double sim_time_s = 2.0;      ///< how far each candidate's arc is predicted
  double sim_step_s = 0.1;      ///< the prediction's sampling step along the arc
  /// The heading is scored where the arc is after this long (at most sim_time_s): over the whole
  /// prediction a turn in place would be scored 2 s of turning later, far past its target.
  double heading_time_s = 0.5;
  double weight_heading = 1.0;  ///< the objective's weights (Fox et al.'s alpha, beta, gamma)
  double weight_clearance = 0.4;
  double weight_speed = 0.3;
  double clearance_max = 15.0;  ///< clearance beyond this scores as this (world units)
  double mover_margin = 1.0;    ///< a predicted mover counts as this much larger
  int carrot_cells = 3;         ///< geodesic heading: lattice cells down the field
  double control_dt = 0.1;      ///< its own loop's step when it solves a static scene (Solve)
  /// Static scenes: simulated seconds of its own loop before the run is a timeout (as the
  /// closed loop's max_sim_time_s), so that where dwa is trapped (a local minimum of its
  /// objective) the run ends the same way on any machine, not when the wall clock runs out.
  double max_sim_time_s = 120.0;
  /// Returns an empty string when valid, else the bad field and why.
  std::string Validate() const;
};

/// The geodesic distance field: shortest 8-connected lattice distances to the goal region over
/// the lattice's swept moves, and each cell's next cell toward the goal.
class GoalField {
 public:
  explicit GoalField(const geometry::Problem& problem);
  /// The point `cells` lattice moves down the field from the lattice point nearest p that p
  /// sees (a straight valid motion); the goal once within reach; none when no such cell exists.
  bool Carrot(const geometry::Vec2& p, int cells, geometry::Vec2* out) const;
  /// Distance to the goal through the field from p (+infinity when p sees no reached cell).
  double Distance(const geometry::Vec2& p) const;

 private:
  int Entry(const geometry::Vec2& p) const;
  const geometry::Problem& problem_;
  int nx_ = 0, ny_ = 0;
  double spacing_ = 1.0;
  geometry::Vec2 origin_{0.0, 0.0};
  std::vector<double> dist_;
  std::vector<int> next_;
};

/// One dwa decision loop: admissible wheel-speed pairs within the dynamic window (reachable in
/// one control step under the acceleration bounds, within the wheels' limit, and slow enough to
/// stop before the first predicted contact), scored by heading, clearance to static obstacles
/// and predicted movers (constant velocity over the arc), and speed. A pair whose first control
/// step is not free (exactly, against the static world and the predicted movers) is never
/// admissible.
class DwaController : public method::Controller {
 public:
  DwaController(const geometry::Problem& problem, const DwaOptions& options, double control_dt);
  ~DwaController() override;
  geometry::WheelSpeeds Act(const geometry::Pose2& pose, double t) override;

 private:
  double HeadingScore(const geometry::Pose2& end) const;
  const geometry::Problem& problem_;
  DwaOptions options_;
  double dt_;
  geometry::DiffDriveModel model_;
  std::unique_ptr<GoalField> field_;
  double v_ = 0.0, omega_ = 0.0;  ///< the last command's twist
};

/// `dwa` as a Method: it acts step by step in closed loop (MakeController); on a static scene
/// Solve drives its own loop to the goal and returns the driven trajectory as its path.
class DwaMethod : public method::Method {
 public:
  DwaMethod();
  std::string name() const override { return "dwa"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override { return options_.Validate(); }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;
  std::unique_ptr<method::Controller> MakeController(const geometry::Problem& problem,
                                                     double control_dt, uint64_t seed) override;

 private:
  DwaOptions options_;
};

}  // namespace planbench::planners
