#include "planners/registry.h"

#include <memory>

#include "planners/grid/astar.h"
#include "planners/grid/theta_star.h"
#include "planners/reactive/dwa.h"
#include "planners/sampling/control_planner.h"
#include "planners/sampling/geometric_planner.h"

namespace planbench::planners {
namespace {

template <GeometricPlanner P>
std::unique_ptr<method::Method> MakeGeometric() {
  return std::make_unique<OmplGeometricMethod>(P);
}

template <ControlPlanner P>
std::unique_ptr<method::Method> MakeControl() {
  return std::make_unique<OmplControlMethod>(P);
}

}  // namespace

std::vector<method::MethodInfo> PlannerMethods() {
  using G = GeometricPlanner;
  return {
      {"astar", "A* on the scene's lattice (4 or 8 neighbours, octile heuristic, swept moves)",
       [] { return std::unique_ptr<method::Method>(std::make_unique<AStarMethod>()); }},
      {"theta-star", "Theta*: any-angle search on a 2x refined lattice, World line of sight",
       [] { return std::unique_ptr<method::Method>(std::make_unique<ThetaStarMethod>()); }},
      {"rrt", "OMPL RRT, geometric (stops at the first solution)", MakeGeometric<G::kRrt>},
      {"rrt-connect", "OMPL RRT-Connect, bidirectional (stops at the first solution)",
       MakeGeometric<G::kRrtConnect>},
      {"rrt-star", "OMPL RRT*, asymptotically optimal, anytime (path length)",
       MakeGeometric<G::kRrtStar>},
      {"informed-rrt-star", "OMPL Informed RRT*: RRT* sampling the ellipse of better paths",
       MakeGeometric<G::kInformedRrtStar>},
      {"prm-star", "OMPL PRM*, asymptotically optimal roadmap, anytime",
       MakeGeometric<G::kPrmStar>},
      {"bit-star", "OMPL BIT*: batch informed trees, asymptotically optimal, anytime",
       MakeGeometric<G::kBitStar>},
      {"abit-star", "OMPL ABIT*: BIT* with inflated, truncated searches, anytime",
       MakeGeometric<G::kAbitStar>},
      {"fmt", "OMPL FMT*: fast marching tree on one batch of samples", MakeGeometric<G::kFmt>},
      {"sst", "OMPL SST, control-based with the differential-drive arcs, anytime (arc length)",
       MakeControl<ControlPlanner::kSst>},
      {"krrt", "OMPL kinodynamic RRT, control-based with the differential-drive arcs",
       MakeControl<ControlPlanner::kRrt>},
      {"dwa", "Dynamic Window Approach (Fox et al. 1997), reactive, acts every control step",
       [] { return std::unique_ptr<method::Method>(std::make_unique<DwaMethod>()); }},
  };
}

}  // namespace planbench::planners
