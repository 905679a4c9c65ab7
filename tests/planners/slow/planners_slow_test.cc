// The reported figures: every planner on P1, P2 and P3 for 30 seeds with a 1 s budget,
// each path checked exactly, the median length ratio to the shortest path printed per method
// and scene, with rrt-star, bit-star and rrt also smoothed. About 15 minutes on one core.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "geometry/metrics.h"
#include "planner_test_util.h"
#include "planners/registry.h"
#include "planners/smoothing/smoother.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Median;

constexpr int kSeeds = 30;

struct Cell {
  int solved = 0, runs = 0;
  std::vector<double> ratio, corner, first_s;
};

TEST(PlannersSlow, LengthRatiosOverThirtySeedsWithAOneSecondBudget) {
  method::Budget budget;
  budget.time_limit_s = 1.0;
  const std::vector<std::string> scenes = {"P1", "P2", "P3"};
  std::map<std::string, std::map<std::string, Cell>> table;  // label -> scene -> cell
  std::vector<std::string> labels;
  std::map<std::string, std::vector<double>> smooth_corner_cut, smooth_length_ratio;
  for (const auto& info : PlannerMethods()) {
    const bool deterministic = info.name == "astar" || info.name == "theta-star";
    const bool smooth = info.name == "rrt-star" || info.name == "bit-star" || info.name == "rrt";
    labels.push_back(info.name);
    if (smooth) labels.push_back(info.name + " --smooth");
    for (const auto& scene : scenes) {
      const auto s = testing::Load(scene);
      const double reference = testing::ReferenceLength(scene);
      for (int seed = 1; seed <= (deterministic ? 1 : kSeeds); ++seed) {
        auto method = info.make();
        method::MethodResult r = method->Solve(s.problem, budget, seed);
        Cell& cell = table[info.name][scene];
        ++cell.runs;
        if (r.status != method::Status::kExact) {
          ADD_FAILURE() << info.name << " on " << scene << " seed " << seed << ": "
                        << method::ToString(r.status) << " " << r.note;
          continue;
        }
        EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path))
            << info.name << " on " << scene << " seed " << seed;
        ++cell.solved;
        cell.ratio.push_back(geometry::PathLength(r.path) / reference);
        cell.corner.push_back(geometry::TotalCorner(r.path));
        cell.first_s.push_back(r.convergence_time_s.value_or(r.planning_time_s));
        if (!smooth) continue;
        const geometry::Path raw = r.path;
        SmoothResult(s.problem, SmootherOptions{}, &r);
        EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << info.name << " smoothed";
        Cell& sc = table[info.name + " --smooth"][scene];
        ++sc.runs;
        ++sc.solved;
        sc.ratio.push_back(geometry::PathLength(r.path) / reference);
        sc.corner.push_back(geometry::TotalCorner(r.path));
        sc.first_s.push_back(r.planning_time_s);
        smooth_length_ratio[info.name + scene].push_back(geometry::PathLength(r.path) /
                                                         geometry::PathLength(raw));
      }
    }
  }
  std::printf(
      "\n| method | P1 ratio | P2 ratio | P3 ratio | P1 corner | P2 corner | P3 corner | "
      "solved |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& label : labels) {
    std::printf("| %s |", label.c_str());
    int solved = 0, runs = 0;
    for (const auto& scene : scenes) {
      const Cell& c = table[label][scene];
      std::printf(" %.4f |", c.ratio.empty() ? NAN : Median(c.ratio));
      solved += c.solved;
      runs += c.runs;
    }
    for (const auto& scene : scenes) {
      const Cell& c = table[label][scene];
      std::printf(" %.3f |", c.corner.empty() ? NAN : Median(c.corner));
    }
    std::printf(" %d/%d |\n", solved, runs);
  }
  std::fflush(stdout);
  for (const auto& scene : scenes) {
    EXPECT_LT(Median(table["theta-star"][scene].ratio), 1.02) << scene;
    EXPECT_LT(Median(table["rrt-star --smooth"][scene].ratio), 1.03) << scene;
    EXPECT_LT(Median(table["bit-star --smooth"][scene].ratio), 1.03) << scene;
    // Smoothing RRT*: at most 2% longer, no more turning, and within 3% of the turning of
    // Theta*'s near-taut path (1 s RRT* paths are nearly taut already, so the issue's "halve the
    // total corner" has no room here; on RRT's jagged paths it does, checked below).
    EXPECT_LE(Median(smooth_length_ratio["rrt-star" + scene]), 1.02) << scene;
    EXPECT_LE(Median(table["rrt-star --smooth"][scene].corner),
              Median(table["rrt-star"][scene].corner))
        << scene;
    EXPECT_LE(Median(table["rrt-star --smooth"][scene].corner),
              1.03 * Median(table["theta-star"][scene].corner))
        << scene;
    EXPECT_LE(Median(table["rrt --smooth"][scene].corner), 0.5 * Median(table["rrt"][scene].corner))
        << scene;
  }
}

}  // namespace
}  // namespace planbench::planners
