// A CI-sized closed-loop experiment end to end: `run` drives every method among the movers,
// `verify` accepts the records, and every solved trajectory is free of the static and the moving
// obstacles by the independent oracle (tests/support/exact_moving.h), not by the World's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/world.h"
#include "maps/scene.h"
#include "support/exact_moving.h"
#include "support/run_command.h"

namespace planbench::bench {
namespace {

using testing::RunCommand;

const std::string kBin = PLANBENCH_BINARY;

/// The chord between two trajectory points stays within e = v |omega| h^2 / 8 of the driven arc,
/// so a chord that keeps r + e from an obstacle proves the arc keeps r.
double ArcChordBound(const nlohmann::json& a, const nlohmann::json& b) {
  const double h = b[3].get<double>() - a[3].get<double>();
  if (!(h > 0.0)) return 0.0;
  const double dtheta = std::remainder(b[2].get<double>() - a[2].get<double>(), 2 * geometry::kPi);
  const double chord =
      std::hypot(b[0].get<double>() - a[0].get<double>(), b[1].get<double>() - a[1].get<double>());
  // v <= chord / h / (sinc of half the turn) <= 1.6 chord / h for turns under a right angle.
  return 1.6 * chord / h * std::abs(dtheta / h) * h * h / 8.0;
}

TEST(DynamicExperiment, EverySolvedTrajectoryIsFreeByTheOracle) {
  const std::string dir = ::testing::TempDir() + "dynamic_small";
  std::filesystem::remove_all(dir);  // a fresh run, not one left by an earlier test
  const auto run = RunCommand(kBin + " run " + PLANBENCH_TEST_RESOURCES +
                              "/dynamic-small.yaml --jobs 2 --out " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto verify = RunCommand(kBin + " verify " + dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  std::ifstream in(dir + "/records.jsonl");
  std::string line;
  int records = 0, solved = 0, checked_steps = 0;
  while (std::getline(in, line)) {
    const auto r = nlohmann::json::parse(line);
    ++records;
    ASSERT_TRUE(r.contains("trajectory")) << line.substr(0, 200);
    EXPECT_TRUE(r.contains("decision_time_s"));
    if (r["status"] == "collision") {
      EXPECT_FALSE(r["solved"].get<bool>());
      EXPECT_TRUE(r["collision"].is_object());
    }
    if (!r["solved"].get<bool>()) continue;
    ++solved;
    EXPECT_TRUE(r["collision"].is_null());
    EXPECT_GT(r["spl"].get<double>(), 0.0);
    const maps::Scene scene = maps::LoadScene(r["scene"].get<std::string>());
    const double radius = scene.robot.radius;
    std::vector<testing::OracleTrack> tracks;
    const auto& traj = r["trajectory"];
    const double t_end = traj.back()[3].get<double>() + 1.0;
    for (const auto& m : scene.moving)
      tracks.push_back(testing::SimulateMover(m, scene.bounds, t_end));
    testing::OracleTrack still;  // a static obstacle is a mover that stays
    still.t = {0.0};
    still.offset = {{0.0, 0.0}};
    for (size_t k = 0; k + 1 < traj.size(); ++k) {
      const auto &a = traj[k], &b = traj[k + 1];
      const geometry::Vec2 pa{a[0].get<double>(), a[1].get<double>()};
      const geometry::Vec2 pb{b[0].get<double>(), b[1].get<double>()};
      const double t0 = a[3].get<double>(), t1 = b[3].get<double>();
      const double r_check = radius + ArcChordBound(a, b);
      for (size_t i = 0; i < scene.moving.size(); ++i) {
        EXPECT_FALSE(testing::OracleMotionHitsMover(tracks[i], scene.moving[i].shape, pa, t0, pb,
                                                    t1, r_check))
            << r["label"] << " on " << r["scene"] << " seed " << r["seed"] << " step " << k
            << " touches moving " << i + 1;
      }
      for (size_t i = 0; i < scene.obstacles.size(); ++i) {
        EXPECT_FALSE(
            testing::OracleMotionHitsMover(still, scene.obstacles[i], pa, t0, pb, t1, r_check))
            << r["label"] << " on " << r["scene"] << " step " << k << " touches static " << i + 1;
      }
      for (const auto& p : {pa, pb}) {
        EXPECT_TRUE(p.x - radius >= scene.bounds.x_min && p.x + radius <= scene.bounds.x_max &&
                    p.y - radius >= scene.bounds.y_min && p.y + radius <= scene.bounds.y_max);
      }
      ++checked_steps;
    }
  }
  EXPECT_EQ(records, 12);
  EXPECT_GT(solved, 0);  // astar reaches the goal on D2 and crossing (see the replanner's tests)
  EXPECT_GT(checked_steps, 100);
}

}  // namespace
}  // namespace planbench::bench
