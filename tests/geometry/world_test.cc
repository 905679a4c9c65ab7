#include "geometry/world.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "maps/scene.h"
#include "support/exact_geometry.h"

namespace planbench::geometry {
namespace {

using testing::ExactIsValid;
using testing::ExactObstacleClearance;
using testing::ExactRayCast;
using testing::ExactSegmentFree;

const std::string kShared = PLANBENCH_SHARED_DIR;

std::vector<Obstacle> MixedObstacles() {
  return {Box{20, 20, 60, 40}, Circle{120, 60, 15},
          Polygon{{{100, 120}, {160, 110}, {170, 170}, {110, 180}}},
          Polygon{{{30, 150}, {10, 100}, {60, 110}}}};  // clockwise on purpose
}

// Distance of a point from every obstacle boundary, to skip draws on the boundary itself.
double BoundaryDistance(Vec2 p, double r, const std::vector<Obstacle>& obstacles) {
  double best = 1e300;
  for (const auto& o : obstacles) {
    best = std::min(best, std::abs(testing::SignedDistance(p, o) - r));
  }
  return best;
}

void ExpectAgreesWithExact(const World& world, int draws, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto& b = world.bounds();
  std::uniform_real_distribution<double> ux(b.x_min - 5, b.x_max + 5), uy(b.y_min - 5, b.y_max + 5);
  int disagreements = 0, checked = 0;
  for (int k = 0; k < draws; ++k) {
    const Vec2 p{ux(rng), uy(rng)};
    const bool exact = ExactIsValid(p, world.robot_radius(), b, world.obstacles());
    if (world.IsValid(p) != exact) {
      if (BoundaryDistance(p, world.robot_radius(), world.obstacles()) > 1e-9) ++disagreements;
    } else {
      ++checked;
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(checked, draws * 99 / 100);
}

TEST(World, IsValidAgreesWithExactTestOnThePaperScenes) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto scene = maps::LoadScene(kShared + "/scenes/" + name + ".yaml");
    const auto world = scene.BuildWorld();
    SCOPED_TRACE(name);
    ExpectAgreesWithExact(*world, 100000, 42);
  }
}

TEST(World, IsValidAgreesWithExactTestOnCirclesAndPolygons) {
  const World world({0, 0, 200, 200}, 5.0, MixedObstacles());
  ExpectAgreesWithExact(world, 100000, 7);
}

TEST(World, ClearanceMatchesExactDistance) {
  const auto obstacles = MixedObstacles();
  const World world({0, 0, 200, 200}, 5.0, obstacles);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(6.0, 194.0);
  for (int k = 0; k < 5000; ++k) {
    const Vec2 p{u(rng), u(rng)};
    const double exact = ExactObstacleClearance(p, 5.0, obstacles);
    EXPECT_NEAR(world.ObstacleClearance(p), exact, 1e-9) << p.x << "," << p.y;
  }
}

TEST(World, ClearanceIsNegativeInsideAnObstacle) {
  const World world({0, 0, 100, 100}, 2.0, {Box{40, 40, 60, 60}});
  EXPECT_NEAR(world.ObstacleClearance({50, 50}), -12.0, 1e-9);  // 10 to a face, plus the radius
  EXPECT_NEAR(world.ObstacleClearance({50, 35}), 3.0, 1e-9);
  EXPECT_NEAR(world.Clearance(Vec2{50, 4}), 2.0, 1e-9);  // the bounds are nearer
}

TEST(World, TouchingAnObstacleIsACollisionTouchingTheBoundsIsNot) {
  const World world({0, 0, 100, 100}, 5.0, {Box{40, 40, 60, 60}});
  EXPECT_FALSE(world.IsValid(Vec2{50, 35}));  // disc touches the box face
  EXPECT_TRUE(world.IsValid(Vec2{50, 34.999}));
  EXPECT_TRUE(world.IsValid(Vec2{5, 5}));  // disc touches two walls
  EXPECT_FALSE(world.IsValid(Vec2{4.999, 50}));
}

TEST(World, MotionValidityAgreesWithExactSweep) {
  const auto obstacles = MixedObstacles();
  const World world({0, 0, 200, 200}, 5.0, obstacles);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 200.0), len(0.5, 60.0), ang(-kPi, kPi);
  int free = 0, blocked = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a{u(rng), u(rng)};
    const double l = len(rng), t = ang(rng);
    const Vec2 b{a.x + l * std::cos(t), a.y + l * std::sin(t)};
    const bool exact = ExactSegmentFree(a, b, 5.0, world.bounds(), obstacles);
    const bool got = world.IsMotionValid({a.x, a.y, 0}, {b.x, b.y, 0});
    if (got != exact) {
      // Only grazing motions may differ: a free motion that passes within 1e-6 of an obstacle.
      EXPECT_FALSE(got) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
    }
    (exact ? free : blocked)++;
  }
  EXPECT_GT(free, 1000);
  EXPECT_GT(blocked, 1000);
}

TEST(World, MotionThroughAThinWallIsCaughtThoughBothEndsAreFree) {
  const World world({0, 0, 100, 100}, 1.0, {Box{49.9, 0, 50.1, 100}});
  EXPECT_TRUE(world.IsValid(Vec2{10, 50}));
  EXPECT_TRUE(world.IsValid(Vec2{90, 50}));
  EXPECT_FALSE(world.IsMotionValid({10, 50, 0}, {90, 50, 0}));
}

TEST(World, GrazingMotionsAreDecidedExactlyAndFast) {
  const World world({0, 0, 200, 200}, 5.0, {Box{50, 50, 100, 100}, Circle{150, 150, 10}});
  // 1e-6 clear of the inflated box face and of its corner, along the whole face.
  EXPECT_TRUE(world.IsMotionValid({40, 45 - 1e-6, 0}, {110, 45 - 1e-6, 0}));
  EXPECT_TRUE(world.IsMotionValid({45 - 1e-6, 0 + 5, 0}, {45 - 1e-6, 195, 0}));
  // Exactly touching the inflated face: a collision.
  EXPECT_FALSE(world.IsMotionValid({40, 45, 0}, {110, 45, 0}));
  // Tangent to the inflated corner circle of (100, 100): touching, hence a collision.
  const double d = 5.0 / std::sqrt(2.0);
  EXPECT_FALSE(
      world.IsMotionValid({100 + d - 50, 100 + d + 50, 0}, {100 + d + 50, 100 + d - 50, 0}));
  EXPECT_TRUE(world.IsMotionValid({100 + d - 50 + 1e-6, 100 + d + 50 + 1e-6, 0},
                                  {100 + d + 50 + 1e-6, 100 + d - 50 + 1e-6, 0}));
  // Past the disc obstacle at 15 + 1e-7 from its centre.
  EXPECT_TRUE(world.IsMotionValid({120, 165 + 1e-7, 0}, {180, 165 + 1e-7, 0}));
  EXPECT_FALSE(world.IsMotionValid({120, 165 - 1e-7, 0}, {180, 165 - 1e-7, 0}));
}

TEST(World, GrazingArcsAreDecided) {
  const DiffDriveModel model(8.0);
  // A circle of radius 20 around (100, 100) for the centre; a disc obstacle of radius 10 at the
  // centre leaves the robot (radius 5) a gap of 5 - 1e-6 ... 5 + 1e-6.
  for (double gap : {1e-6, -1e-6}) {
    const World world({0, 0, 200, 200}, 5.0, {Circle{100, 100, 15 - gap}});
    const Pose2 start{120, 100, kPi / 2};
    const WheelSpeeds u = model.FromTwist(10.0, 0.5);  // R = 20 counter-clockwise
    EXPECT_EQ(world.IsArcValid(start, u, 2 * kPi / 0.5, model), gap > 0) << gap;
  }
}

TEST(World, MotionAlongTheBoundsIsValid) {
  const World world({0, 0, 200, 200}, 5.0, {Box{0, 40, 120, 55}});
  EXPECT_TRUE(world.IsMotionValid({5, 5, 0}, {5, 30, 0}));
  EXPECT_TRUE(world.IsMotionValid({5, 5, 0}, {195, 5, 0}));
}

TEST(World, ArcValidityChecksTheSweptArcAndTheBounds) {
  const DiffDriveModel model(8.0);
  const World world({0, 0, 100, 100}, 2.0, {Box{45, 20, 55, 30}});
  // Quarter circle of radius 20 around (50, 30) from (30, 30) heading down... passes the box.
  const Pose2 start{30, 25, -kPi / 2};
  const WheelSpeeds u = model.FromTwist(10.0, 0.5);        // R = 20, centre (50, 25)
  const Pose2 end = model.Propagate(start, u, kPi / 0.5);  // half a circle: ends at (70, 25)
  EXPECT_NEAR(end.x, 70.0, 1e-9);
  EXPECT_TRUE(world.IsValid(start));
  EXPECT_TRUE(world.IsValid(end));
  EXPECT_TRUE(
      world.IsArcValid(start, u, kPi / 0.5, model));  // the arc dips to y = 5, under the box
  const Pose2 up{30, 25, kPi / 2};
  const WheelSpeeds right = model.FromTwist(10.0, -0.5);  // centre (50, 25), over the top: y = 45
  EXPECT_TRUE(world.IsArcValid(up, right, kPi / 0.5, model));
  const World low({0, 0, 100, 100}, 2.0, {Box{45, 0, 55, 8}});
  EXPECT_FALSE(low.IsArcValid(start, u, kPi / 0.5, model));  // dips into the box at (50, 5)
  const World small({0, 0, 100, 40}, 2.0, {});
  EXPECT_FALSE(small.IsArcValid(up, right, kPi / 0.5, model));       // y = 45 leaves the bounds
  EXPECT_TRUE(world.IsArcValid({50, 50, 0}, {-3, 3}, 10.0, model));  // rotation in place
}

TEST(World, QueriesAreSafeFromManyThreads) {
  const auto scene = maps::LoadScene(kShared + "/scenes/P1.yaml");
  const auto world = scene.BuildWorld();
  std::vector<int> counts(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(99);  // same draws in every thread: the counts must agree
      std::uniform_real_distribution<double> u(0, 200);
      for (int k = 0; k < 20000; ++k) counts[t] += world->IsValid(Vec2{u(rng), u(rng)});
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 1; t < 4; ++t) EXPECT_EQ(counts[t], counts[0]);
}

TEST(World, EmptyWorldHasOnlyBounds) {
  const World world({0, 0, 10, 10}, 1.0, {});
  EXPECT_TRUE(world.IsValid(Vec2{5, 5}));
  EXPECT_TRUE(std::isinf(world.ObstacleClearance({5, 5})));
  EXPECT_NEAR(world.Clearance(Vec2{5, 5}), 4.0, 1e-12);
  EXPECT_TRUE(world.IsMotionValid({1, 1, 0}, {9, 9, 0}));
}

// The reference for driven trajectories (ExactArcFree) agrees with World::IsArcValid on random
// arcs, except for arcs that graze something to within 1e-3 (where the two may round apart).
TEST(World, ArcValidityAgreesWithTheExactArcReference) {
  const auto obstacles = MixedObstacles();
  const World world({0, 0, 200, 200}, 5.0, obstacles);
  const DiffDriveModel model(8.0);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(5.0, 195.0), angle(-kPi, kPi), wheel(-10.0, 10.0);
  int valid = 0, invalid = 0, grazing = 0;
  for (int k = 0; k < 300; ++k) {
    const Pose2 start{u(rng), u(rng), angle(rng)};
    if (!world.IsValid(start)) continue;
    const WheelSpeeds w{wheel(rng), wheel(rng)};
    const double dt = 3.0;
    const bool fcl = world.IsArcValid(start, w, dt, model);
    const double length = std::abs(DiffDriveModel::LinearSpeed(w)) * dt;
    const int pieces = std::max(1, static_cast<int>(std::ceil(length)));
    bool exact = true;
    double clearance = 1e300;  // dense samples: the arc's least clearance, to spot grazing
    Pose2 prev = start;
    for (int i = 1; i <= pieces; ++i) {
      const Pose2 next = model.Propagate(start, w, dt * i / pieces);
      exact = exact && testing::ExactArcFree(prev, next.position(), 5.0, world.bounds(), obstacles);
      prev = next;
    }
    for (int i = 0; i <= 1000; ++i) {
      const Vec2 p = model.Propagate(start, w, dt * i / 1000).position();
      const auto& b = world.bounds();
      clearance =
          std::min({clearance, ExactObstacleClearance(p, 5.0, obstacles), p.x - 5.0 - b.x_min,
                    b.x_max - p.x - 5.0, p.y - 5.0 - b.y_min, b.y_max - p.y - 5.0});
    }
    if (fcl != exact) {
      EXPECT_LT(std::abs(clearance), 1e-3) << start.x << "," << start.y << "," << start.theta;
      ++grazing;
    }
    (fcl ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 50);
  EXPECT_GT(invalid, 25);
  EXPECT_LT(grazing, 3);
}

TEST(World, RayCastMatchesTheExactReferenceOnBoxesCirclesAndPolygons) {
  const auto obstacles = MixedObstacles();
  const World world({0, 0, 200, 200}, 5.0, obstacles);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 205.0), angle(-kPi, kPi);
  int hits = 0, inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{u(rng), u(rng)};
    // Axis-aligned rays and random ones; a short range and an unbounded one.
    const double a = k % 5 == 0 ? (k / 5 % 4) * kPi / 2 : angle(rng);
    const double range = k % 2 == 0 ? 40.0 : std::numeric_limits<double>::infinity();
    const double exact = ExactRayCast(p, a, range, world.bounds(), obstacles);
    const double got = world.RayCast(p, a, range);
    ASSERT_NEAR(got, exact, 1e-9 * std::max(1.0, exact)) << p.x << "," << p.y << " at " << a;
    hits += exact > 0.0 && exact < range;
    inside += exact == 0.0;
  }
  EXPECT_GT(hits, 10000);  // most rays end on something, some start inside
  EXPECT_GT(inside, 1000);
}

TEST(World, RayCastMatchesTheExactReferenceOnThePaperScenes) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto scene = maps::LoadScene(kShared + "/scenes/" + name + ".yaml");
    const auto world = scene.BuildWorld();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 200.0), angle(-kPi, kPi);
    for (int k = 0; k < 5000; ++k) {
      const Vec2 p{u(rng), u(rng)};
      const double a = angle(rng);
      ASSERT_NEAR(world->RayCast(p, a, 60.0),
                  ExactRayCast(p, a, 60.0, world->bounds(), world->obstacles()), 1e-9)
          << name;
    }
  }
}

TEST(World, RayCastKnownDistances) {
  const World world(
      {0, 0, 100, 100}, 1.0,
      {Box{40, 40, 60, 60}, Circle{20, 80, 5}, Polygon{{{80, 10}, {90, 10}, {85, 20}}}});
  EXPECT_NEAR(world.RayCast({10, 50}, 0.0, 100.0), 30.0, 1e-12);      // to the box's face
  EXPECT_NEAR(world.RayCast({10, 50}, 0.0, 20.0), 20.0, 1e-12);       // capped at the range
  EXPECT_NEAR(world.RayCast({10, 50}, kPi, 100.0), 10.0, 1e-12);      // to the bounds
  EXPECT_NEAR(world.RayCast({20, 50}, kPi / 2, 100.0), 25.0, 1e-12);  // the circle's bottom
  EXPECT_NEAR(world.RayCast({85, 0.5}, kPi / 2, 100.0), 9.5, 1e-12);  // the triangle's base
  EXPECT_EQ(world.RayCast({50, 50}, 0.3, 100.0), 0.0);                // inside the box
  EXPECT_EQ(world.RayCast({40, 50}, kPi, 100.0), 0.0);                // on its face
  EXPECT_EQ(world.RayCast({-1, 50}, 0.0, 100.0), 0.0);                // outside the bounds
  EXPECT_EQ(world.RayCast({10, 50}, 0.0, 0.0), 0.0);
}

TEST(World, RayFanEqualsSeparateRayCasts) {
  const World world({0, 0, 200, 200}, 5.0, MixedObstacles());
  std::vector<double> angles;
  for (int k = 0; k < 16; ++k) angles.push_back(0.1 + k * 2 * kPi / 16);
  std::vector<double> fan(angles.size());
  for (const Vec2 p : {Vec2{5, 5}, Vec2{90, 90}, Vec2{140, 40}, Vec2{30, 120}}) {
    world.RayFan(p, angles.data(), static_cast<int>(angles.size()), 50.0, fan.data());
    for (size_t k = 0; k < angles.size(); ++k) EXPECT_EQ(fan[k], world.RayCast(p, angles[k], 50.0));
  }
}

TEST(World, RayCastsAreSafeFromManyThreads) {
  const auto scene = maps::LoadScene(kShared + "/scenes/P1.yaml");
  const auto world = scene.BuildWorld();
  std::vector<double> sums(4, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(8);
      std::uniform_real_distribution<double> u(0, 200), a(-kPi, kPi);
      for (int k = 0; k < 20000; ++k) sums[t] += world->RayCast(Vec2{u(rng), u(rng)}, a(rng), 50);
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 1; t < 4; ++t) EXPECT_EQ(sums[t], sums[0]);
}

}  // namespace
}  // namespace planbench::geometry
