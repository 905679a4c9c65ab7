#pragma once
/// OMPL's geometric planners on the disc robot (Sucan, Moll & Kavraki, "The Open Motion Planning
/// Library", IEEE RAM 19(4), 2012), with the World as validity checker and motion validator.

#include <string>

#include "method/method.h"

namespace planbench::planners {

/// Which OMPL geometric planner, each after its paper:
/// RRT (LaValle 1998), RRT-Connect (Kuffner & LaValle 2000), RRT* and PRM* (Karaman & Frazzoli
/// 2011), Informed RRT* (Gammell, Srinivasa & Barfoot 2014), BIT* (Gammell, Srinivasa & Barfoot
/// 2015), ABIT* (Strub & Gammell 2020), FMT* (Janson, Schmerling, Clark & Pavone 2015).
/// (OMPL 1.5's AIT* and LBT-RRT were tried and left out: AIT* missed 3 of 10 seeds on P3 within
/// 1 s, and LBT-RRT reports a lower bound, not its path's cost, as its best cost.)
enum class GeometricPlanner {
  kRrt,
  kRrtConnect,
  kRrtStar,
  kInformedRrtStar,
  kPrmStar,
  kBitStar,
  kAbitStar,
  kFmt,
};

/// Options of the OMPL geometric planners: the one place of their settings and defaults. Each
/// planner declares (and the run record lists) only the fields it uses; their ranges are the
/// checks of those declarations. No combination of them is invalid.
struct GeometricPlannerOptions {
  double range = 0.0;           ///< rrt, rrt-connect, (informed) rrt-star; 0: OMPL's default
  double goal_bias = 0.05;      ///< rrt, (informed) rrt-star
  double rewire_factor = 1.1;   ///< (informed) rrt-star, bit-star, abit-star; fmt's radius
  int samples_per_batch = 100;  ///< bit-star, abit-star
  bool prune = false;           ///< bit-star, abit-star: OMPL's graph pruning (see its param)
  int num_samples = 1000;       ///< fmt
  bool simplify = false;
  bool stop_on_first_solution = false;  ///< anytime planners
};

/// An OMPL geometric planner as a Method. The state space is the plane (a disc robot's heading
/// does not change what it collides with), bounded by the centres that keep the disc inside the
/// world; states are checked by World::IsValid and straight motions by World::IsMotionValid,
/// which cannot miss a collision; the goal is the goal point with the goal tolerance; the
/// objective is path length. The budget is enforced through the termination condition, which
/// for anytime planners also records the best cost over time.
///
/// Reproducibility: OMPL's random streams are seeded from the run seed (see OmplRun), so a seed
/// fixes every sample the planner draws. Planners that stop on their own (rrt, rrt-connect, fmt)
/// then return the same path for the same seed; anytime planners improve along the same
/// sequence of solutions, but where the clock stops them depends on the machine, unless
/// stop_on_first_solution ends them inside OMPL at the first solution (then the same seed gives
/// the same path). PRM*'s roadmap growth and its solution check are two threads, and its
/// phases alternate by the clock: it is reproducible only in distribution.
class OmplGeometricMethod : public method::Method {
 public:
  explicit OmplGeometricMethod(GeometricPlanner planner);
  std::string name() const override;
  method::Capabilities capabilities() const override;
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  GeometricPlanner planner_;
  GeometricPlannerOptions options_;
};

}  // namespace planbench::planners
