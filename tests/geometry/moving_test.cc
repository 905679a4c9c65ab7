#include "geometry/moving.h"

#include <gtest/gtest.h>

#include <random>

#include "support/exact_moving.h"

namespace planbench::geometry {
namespace {

const Bounds kBounds{0, 0, 100, 100};

MovingObstacle Bouncer(Obstacle shape, Vec2 v) {
  MovingObstacle m;
  m.shape = std::move(shape);
  m.velocity = v;
  return m;
}

MovingObstacle Follower(Obstacle shape, std::vector<Vec2> w, double speed, MoverMode mode) {
  MovingObstacle m;
  m.shape = std::move(shape);
  m.has_waypoints = true;
  m.waypoints = std::move(w);
  m.speed = speed;
  m.mode = mode;
  return m;
}

void ExpectNear(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

TEST(MoverPath, ABouncingDiscReflectsWhereItsEdgeMeetsABound) {
  // Centre range in x is [5, 95]; from 50 at 10/s it meets x = 95 at t = 4.5.
  const MoverPath path(Bouncer(Circle{50, 50, 5}, {10, 0}), kBounds);
  ExpectNear(path.Offset(4.5), {45, 0});
  ExpectNear(path.Offset(5.5), {35, 0});
  ExpectNear(path.Offset(4.5 + 9.0 + 1.0), {-35, 0});  // back past the start to x = 5, then on
  std::vector<double> b;
  path.Breakpoints(0, 20, &b);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0], 4.5, 1e-12);
  EXPECT_NEAR(b[1], 13.5, 1e-12);
}

TEST(MoverPath, AMoverThatDoesNotBounceLeavesTheBounds) {
  auto m = Bouncer(Box{40, 40, 50, 50}, {0, -20});
  m.bounce = false;
  const MoverPath path(m, kBounds);
  ExpectNear(path.Offset(10), {0, -200});
  std::vector<double> b;
  path.Breakpoints(0, 100, &b);
  EXPECT_TRUE(b.empty());
}

TEST(MoverPath, WaypointModesLoopYoyoAndOnce) {
  const std::vector<Vec2> w{{10, 10}, {20, 10}, {20, 20}};
  const Circle c{10, 10, 1};
  const MoverPath loop(Follower(c, w, 1, MoverMode::kLoop), kBounds);
  const MoverPath yoyo(Follower(c, w, 1, MoverMode::kYoyo), kBounds);
  const MoverPath once(Follower(c, w, 1, MoverMode::kOnce), kBounds);
  // Loop: 10 + 10 + sqrt(200) around; yoyo: 40 there and back; once: stops at 20.
  ExpectNear(loop.Offset(15), {10, 5});
  ExpectNear(loop.Offset(20 + std::sqrt(200.0) + 5), {5, 0});
  ExpectNear(yoyo.Offset(25), {10, 5});
  ExpectNear(yoyo.Offset(42), {2, 0});
  ExpectNear(once.Offset(1000), {10, 10});
  std::vector<double> b;
  yoyo.Breakpoints(0, 41, &b);
  EXPECT_EQ(b, (std::vector<double>{10, 20, 30, 40}));
}

TEST(MoverPath, ClosedFormAgreesWithAnEventSimulation) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = 1 + 9 * u(rng);
    const Vec2 c{r + (100 - 2 * r) * u(rng), r + (100 - 2 * r) * u(rng)};
    MovingObstacle m;
    if (trial % 2 == 0) {
      m = Bouncer(Circle{c.x, c.y, r}, {30 * u(rng) - 15, 30 * u(rng) - 15});
    } else {
      std::vector<Vec2> w{c};
      for (int k = 0; k < 1 + trial % 3; ++k) w.push_back({100 * u(rng), 100 * u(rng)});
      m = Follower(Box{c.x - r, c.y - r, c.x + r, c.y + r}, w, 0.5 + 10 * u(rng),
                   static_cast<MoverMode>(trial % 3));
    }
    const MoverPath path(m, kBounds);
    const auto track = testing::SimulateMover(m, kBounds, 60);
    for (int k = 0; k < 10; ++k) {
      const double t = 60 * u(rng);
      const Vec2 a = path.Offset(t), b = track.At(t);
      ASSERT_NEAR(a.x, b.x, 1e-7) << "trial " << trial << " t " << t;
      ASSERT_NEAR(a.y, b.y, 1e-7) << "trial " << trial << " t " << t;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 20000);
}

TEST(MovingObstacle, DescriptionsNameShapeAndMotion) {
  EXPECT_EQ(DescribeShape(Circle{60, 100, 4}), "circle r 4 at (60, 100)");
  EXPECT_EQ(
      DescribeMotion(Follower(Circle{60, 100, 4}, {{60, 100}, {140, 100}}, 6, MoverMode::kYoyo)),
      "waypoints x2 at speed 6, yoyo");
  EXPECT_EQ(DescribeMotion(Bouncer(Circle{1, 1, 1}, {3, 4})), "velocity (3, 4), speed 5, bouncing");
}

}  // namespace
}  // namespace planbench::geometry
