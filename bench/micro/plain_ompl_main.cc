// planbench-plain-ompl: one first-solution query of the plain OMPL program
// (planners/sampling/plain_ompl.h) in a process of its own, as a user of OMPL alone would run
// it: load the scene, build the collision world, then time from seeding OMPL to the extracted
// path. scripts/cold-overhead runs it beside `planbench run` (one query a fresh child process)
// on the same scenes and seeds, which give both the same paths.
//   planbench-plain-ompl SCENE rrt-star|informed-rrt-star|rrt-connect SEED [TIME_LIMIT_S]
// prints one JSON line: scene, planner, seed, solved, time_s, path_length, poses.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "geometry/metrics.h"
#include "maps/scene.h"
#include "planners/sampling/plain_ompl.h"

int main(int argc, char** argv) {
  namespace planners = planbench::planners;
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr,
                 "usage: planbench-plain-ompl SCENE rrt-star|informed-rrt-star|rrt-connect SEED "
                 "[TIME_LIMIT_S]\n");
    return 2;
  }
  const std::string planner_name = argv[2];
  planners::GeometricPlanner planner;
  if (planner_name == "rrt-star") {
    planner = planners::GeometricPlanner::kRrtStar;
  } else if (planner_name == "informed-rrt-star") {
    planner = planners::GeometricPlanner::kInformedRrtStar;
  } else if (planner_name == "rrt-connect") {
    planner = planners::GeometricPlanner::kRrtConnect;
  } else {
    std::fprintf(stderr, "planbench-plain-ompl: unknown planner '%s'\n", argv[2]);
    return 2;
  }
  const uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  const double time_limit_s = argc == 5 ? std::strtod(argv[4], nullptr) : 10.0;
  try {
    const planbench::maps::Scene scene = planbench::maps::LoadScene(argv[1]);
    const auto world = scene.BuildWorld();
    const planbench::geometry::Problem problem = scene.MakeProblem(world);
    const auto start = std::chrono::steady_clock::now();
    const planbench::geometry::Path path =
        planners::PlainOmplFirstSolution(problem, planner, {}, seed, time_limit_s);
    const double time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "{\"scene\": \"%s\", \"planner\": \"%s\", \"seed\": %llu, \"solved\": %s, "
        "\"time_s\": %.9g, \"path_length\": %.17g, \"poses\": %zu}\n",
        scene.name.c_str(), planner_name.c_str(), static_cast<unsigned long long>(seed),
        path.empty() ? "false" : "true", time_s,
        path.empty() ? 0.0 : planbench::geometry::PathLength(path), path.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "planbench-plain-ompl: %s\n", e.what());
    return 2;
  }
  return 0;
}
