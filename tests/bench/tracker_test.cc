// The pure-pursuit tracker: it follows a polyline's segments without cutting its corners.
#include "bench/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/planar.h"

namespace planbench::bench {
namespace {

TEST(PurePursuit, FollowsAnLShapedPathWithinHalfAUnitAndReachesItsEnd) {
  const geometry::Robot robot{5.0, 8.0, 10.0};
  PurePursuit tracker(robot, 0.1, 3.0);
  const geometry::Path path = {{0, 0, 0}, {30, 0, 0}, {30, 30, 0}};
  tracker.SetPath(path);
  const geometry::DiffDriveModel model(robot.wheel_base);
  geometry::Pose2 pose{0, 0, 0};
  double worst = 0.0;
  int steps = 0;
  while (geometry::Distance(pose.position(), {30, 30}) > 0.5 && steps < 200) {
    const geometry::WheelSpeeds u = tracker.Track(pose);
    EXPECT_LE(std::max(std::abs(u.left), std::abs(u.right)), 10.0 + 1e-9);
    pose = model.Propagate(pose, u, 0.1);
    worst = std::max(
        worst,
        std::min(geometry::planar::PointSegmentDistance(pose.position(), {0, 0}, {30, 0}),
                 geometry::planar::PointSegmentDistance(pose.position(), {30, 0}, {30, 30})));
    ++steps;
  }
  EXPECT_LT(steps, 200);
  EXPECT_LT(worst, 0.5);
}

TEST(PurePursuit, WithoutAPathItStands) {
  PurePursuit tracker({5.0, 8.0, 10.0}, 0.1, 3.0);
  const auto u = tracker.Track({1, 2, 0});
  EXPECT_EQ(u.left, 0.0);
  EXPECT_EQ(u.right, 0.0);
}

}  // namespace
}  // namespace planbench::bench
