#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <random>

#include "geometry/world.h"
#include "support/exact_geometry.h"
#include "support/exact_moving.h"

namespace planbench::geometry {
namespace {

const Bounds kBounds{0, 0, 100, 100};

MovingObstacle Disc(double cx, double cy, double r, Vec2 v) {
  MovingObstacle m;
  m.shape = Circle{cx, cy, r};
  m.velocity = v;
  return m;
}

TEST(WorldMoving, AStaticWorldHasNoMoversAndTheTimedQueriesAgreeWithTheStaticOnes) {
  const World world(kBounds, 5, {Box{40, 40, 60, 60}});
  EXPECT_FALSE(world.HasMovers());
  EXPECT_TRUE(world.IsValidAt(Vec2{10, 10}, 3.0));
  EXPECT_FALSE(world.IsValidAt(Vec2{50, 50}, 3.0));
  EXPECT_EQ(world.Separation({10, 10}, 0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(world.IsMotionValidAt(Pose2{10, 10, 0}, 0, Pose2{90, 10, 0}, 5));
  EXPECT_FALSE(world.IsMotionValidAt(Pose2{10, 50, 0}, 0, Pose2{90, 50, 0}, 5));
}

TEST(WorldMoving, ADiscCrossingTheRobotsPathCollidesOnlyWhenItIsThereInTime) {
  // The mover goes down x = 50 at 10/s from y = 90; the robot crosses y = 50 along x.
  const World world(kBounds, 2, {}, {Disc(50, 90, 3, {0, -10})});
  ASSERT_TRUE(world.HasMovers());
  // At t = 4 the mover is at (50, 50): the robot passing (50, 50) at t = 4 collides...
  EXPECT_FALSE(world.IsMotionValidAt(Pose2{10, 50, 0}, 0, Pose2{90, 50, 0}, 8));
  // ... passing it at t = 1 does not (the mover is at y = 80 then).
  EXPECT_TRUE(world.IsMotionValidAt(Pose2{10, 50, 0}, 0, Pose2{90, 50, 0}, 2));
  EXPECT_FALSE(world.IsValidAt(Vec2{50, 50}, 4.0));
  EXPECT_EQ(world.MoverHitAt({50, 50}, 4.0), 0);
  EXPECT_NEAR(world.Separation({50, 40}, 4.0), 5.0, 1e-12);
  const auto contact = world.FirstMoverContact(Pose2{10, 50, 0}, 0, Pose2{90, 50, 0}, 8);
  EXPECT_EQ(contact.mover, 0);
  EXPECT_GT(contact.t, 3.0);
  EXPECT_LT(contact.t, 4.0);
  // Standing still where the mover passes: collides over [0, 10], not over [0, 3].
  EXPECT_FALSE(world.IsMotionValidAt(Pose2{50, 50, 0}, 0, Pose2{50, 50, 0}, 10));
  EXPECT_TRUE(world.IsMotionValidAt(Pose2{50, 50, 0}, 0, Pose2{50, 50, 0}, 3));
}

TEST(WorldMoving, TouchingAMoverIsACollisionAndBadTimesAreNeverValid) {
  const World world(kBounds, 5, {}, {Disc(50, 50, 5, {0, 0})});
  EXPECT_FALSE(world.IsValidAt(Vec2{60, 50}, 1.0));  // centres 10 apart: the discs touch
  EXPECT_TRUE(world.IsValidAt(Vec2{60.000001, 50}, 1.0));
  EXPECT_FALSE(world.IsValidAt(Vec2{90, 90}, -1.0));
  EXPECT_FALSE(world.IsValidAt(Vec2{90, 90}, std::nan("")));
  EXPECT_FALSE(world.IsMotionValidAt(Pose2{90, 90, 0}, 2, Pose2{80, 90, 0}, 1));
}

TEST(WorldMoving, ABouncingMoverIsCheckedAcrossItsReflection) {
  // From x = 80 at 10/s it reflects at x = 95 (t = 1.5) and is back at x = 85 at t = 2.5.
  const World world(kBounds, 2, {}, {Disc(80, 50, 5, {10, 0})});
  EXPECT_NEAR(world.MoverCentre(0, 2.5).x, 85, 1e-12);
  // The robot waits at (87, 58) over [0, 3]: the mover passes under it twice at distance 8.
  EXPECT_TRUE(world.IsMotionValidAt(Pose2{87, 58, 0}, 0, Pose2{87, 58, 0}, 3));
  EXPECT_FALSE(world.IsMotionValidAt(Pose2{87, 56, 0}, 0, Pose2{87, 56, 0}, 3));
}

// --- Against the oracle (tests/support/exact_moving.h) ---

Polygon RandomConvex(std::mt19937_64& rng, Vec2 c, double radius) {
  std::uniform_real_distribution<double> u(0, 1);
  for (;;) {
    const int n = 3 + static_cast<int>(4 * u(rng));
    std::vector<double> a;
    for (int i = 0; i < n; ++i) a.push_back(2 * kPi * u(rng));
    std::sort(a.begin(), a.end());
    Polygon p;
    for (double t : a)
      p.vertices.push_back({c.x + radius * std::cos(t), c.y + radius * std::sin(t)});
    if (!IsStrictlyConvex(p.vertices)) continue;
    if (u(rng) < 0.5) std::reverse(p.vertices.begin(), p.vertices.end());
    return p;
  }
}

MovingObstacle RandomMover(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double size = 1 + 11 * u(rng);
  const Vec2 c{15 + 70 * u(rng), 15 + 70 * u(rng)};
  MovingObstacle m;
  const int shape = static_cast<int>(3 * u(rng));
  if (shape == 0) m.shape = Circle{c.x, c.y, size};
  if (shape == 1) m.shape = Box{c.x - size, c.y - 0.5 * size, c.x + size, c.y + 0.5 * size};
  if (shape == 2) m.shape = RandomConvex(rng, c, size);
  const Vec2 centre = ShapeCentre(m.shape);
  if (u(rng) < 0.5) {
    m.velocity = {40 * u(rng) - 20, 40 * u(rng) - 20};
    m.bounce = u(rng) < 0.8;
  } else {
    m.has_waypoints = true;
    m.waypoints = {centre};
    const int n = 1 + static_cast<int>(3 * u(rng));
    for (int k = 0; k < n; ++k) m.waypoints.push_back({100 * u(rng), 100 * u(rng)});
    m.speed = 0.5 + 15 * u(rng);
    m.mode = static_cast<MoverMode>(static_cast<int>(3 * u(rng)));
  }
  return m;
}

struct OracleFigures {
  int cases = 0, disagreements = 0, excluded = 0, collisions = 0;
};

// Random movers of every shape and motion and random robot motions: IsMotionValidAt against the
// oracle. A case whose oracle answer differs for the radius grown or shrunk by 1e-9 grazes a
// mover to within 1e-9 and is counted as excluded, not compared.
OracleFigures CompareWithOracle(int cases, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  OracleFigures f;
  for (int c = 0; c < cases; ++c) {
    const double r = 0.5 + 5 * u(rng);
    std::vector<MovingObstacle> movers;
    const int n = 1 + static_cast<int>(3 * u(rng));
    for (int k = 0; k < n; ++k) movers.push_back(RandomMover(rng));
    const World world(kBounds, r, {}, movers);
    const Pose2 a{r + (100 - 2 * r) * u(rng), r + (100 - 2 * r) * u(rng), 0};
    const Pose2 b{r + (100 - 2 * r) * u(rng), r + (100 - 2 * r) * u(rng), 0};
    const double t0 = 30 * u(rng);
    const double pick = u(rng);
    const double t1 = t0 + (pick < 0.1 ? 0.0 : pick < 0.3 ? 0.5 * u(rng) : 8 * u(rng));
    bool hit = false, grown = false, shrunk = false;
    for (const auto& m : movers) {
      const auto track = testing::SimulateMover(m, kBounds, t1 + 1);
      hit |= testing::OracleMotionHitsMover(track, m.shape, a.position(), t0, b.position(), t1, r);
      grown |= testing::OracleMotionHitsMover(track, m.shape, a.position(), t0, b.position(), t1,
                                              r + 1e-9);
      shrunk |= testing::OracleMotionHitsMover(track, m.shape, a.position(), t0, b.position(), t1,
                                               r - 1e-9);
    }
    ++f.cases;
    if (grown != shrunk) {
      ++f.excluded;
      continue;
    }
    f.collisions += hit;
    if (world.IsMotionValidAt(a, t0, b, t1) == hit) {
      if (++f.disagreements <= 5) {
        ADD_FAILURE() << "case " << c << ": world says " << (hit ? "valid" : "invalid")
                      << ", oracle says " << (hit ? "collision" : "free");
      }
    }
  }
  return f;
}

TEST(WorldMoving, MotionChecksAgreeWithTheOracleOn100000RandomCases) {
  const auto start = std::chrono::steady_clock::now();
  const int cases = std::getenv("PLANBENCH_ORACLE_CASES")
                        ? std::atoi(std::getenv("PLANBENCH_ORACLE_CASES"))
                        : 100000;
  const OracleFigures f = CompareWithOracle(cases, 20);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "oracle: " << f.cases << " cases, " << f.disagreements << " disagreements, "
            << f.excluded << " excluded within 1e-9 of touching, " << f.collisions
            << " collisions, " << s << " s\n";
  EXPECT_EQ(f.disagreements, 0);
  EXPECT_EQ(f.cases, cases);
  EXPECT_GT(f.collisions, cases / 10);
  EXPECT_LT(f.collisions, cases - cases / 10);
}

// A relative motion that passes a mover at exactly r + delta: along the tangent of the shape grown
// by r + delta at a point of its boundary (the grown shape is convex, so the tangent supports it).
struct Graze {
  MovingObstacle mover;
  Vec2 q_a, q_b;  // the robot's centre relative to the mover, at t0 and t1
};

Graze MakeGraze(std::mt19937_64& rng, double clearance) {
  std::uniform_real_distribution<double> u(0, 1);
  Graze g;
  g.mover = RandomMover(rng);
  g.mover.has_waypoints = false;  // one linear piece over any interval
  g.mover.bounce = false;
  g.mover.velocity = {40 * u(rng) - 20, 40 * u(rng) - 20};
  Vec2 foot, n;
  if (const auto* c = std::get_if<Circle>(&g.mover.shape)) {
    const double a = 2 * kPi * u(rng);
    n = {std::cos(a), std::sin(a)};
    foot = {c->cx + c->r * n.x, c->cy + c->r * n.y};
  } else {
    std::vector<Vec2> v;
    if (const auto* b = std::get_if<Box>(&g.mover.shape)) {
      v = {{b->x_min, b->y_min}, {b->x_max, b->y_min}, {b->x_max, b->y_max}, {b->x_min, b->y_max}};
    } else {
      v = CounterClockwise(std::get<Polygon>(g.mover.shape).vertices);
    }
    const size_t k = static_cast<size_t>(u(rng) * v.size()) % v.size();
    auto normal = [&](size_t i) {  // outward normal of edge i -> i + 1
      const Vec2 &a = v[i], &b = v[(i + 1) % v.size()];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      return Vec2{(b.y - a.y) / len, -(b.x - a.x) / len};
    };
    if (u(rng) < 0.5) {  // an edge's interior
      const Vec2 &a = v[k], &b = v[(k + 1) % v.size()];
      const double f = u(rng);
      foot = {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      n = normal(k);
    } else {  // a vertex, with a normal of its cone
      const Vec2 n1 = normal((k + v.size() - 1) % v.size()), n2 = normal(k);
      const double w = u(rng);
      n = {(1 - w) * n1.x + w * n2.x, (1 - w) * n1.y + w * n2.y};
      const double len = std::hypot(n.x, n.y);
      n = {n.x / len, n.y / len};
      foot = v[k];
    }
  }
  const Vec2 p{foot.x + clearance * n.x, foot.y + clearance * n.y};
  const double l1 = 0.1 + 20 * u(rng), l2 = 0.1 + 20 * u(rng);
  g.q_a = {p.x + l1 * n.y, p.y - l1 * n.x};
  g.q_b = {p.x - l2 * n.y, p.y + l2 * n.x};
  return g;
}

TEST(WorldMoving, GrazingMotionsAreDecidedExactly) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  const Bounds wide{-1000, -1000, 1000, 1000};
  int wrong = 0, oracle_wrong = 0;
  const int cases = 20000;
  for (int c = 0; c < cases; ++c) {
    const double r = 0.5 + 5 * u(rng);
    const double delta = (u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -8 + 2 * u(rng));
    const Graze g = MakeGraze(rng, r + delta);
    const World world(wide, r, {}, {g.mover});
    const double t0 = 10 * u(rng), t1 = t0 + 0.01 + 5 * u(rng);
    const Vec2 v = g.mover.velocity;
    const Pose2 a{g.q_a.x + v.x * t0, g.q_a.y + v.y * t0, 0};
    const Pose2 b{g.q_b.x + v.x * t1, g.q_b.y + v.y * t1, 0};
    if (world.IsMotionValidAt(a, t0, b, t1) != (delta > 0)) ++wrong;
    const auto track = testing::SimulateMover(g.mover, wide, t1 + 1);
    if (testing::OracleMotionHitsMover(track, g.mover.shape, a.position(), t0, b.position(), t1,
                                       r) == (delta > 0)) {
      ++oracle_wrong;
    }
  }
  std::cout << "grazing: " << cases << " cases at 1e-8 to 1e-6 from touching, " << wrong
            << " wrong (world), " << oracle_wrong << " wrong (oracle)\n";
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(oracle_wrong, 0);
}

TEST(WorldMoving, ArcChecksAgreeWithDenseSamplingWithinTheSamplingGap) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  const DiffDriveModel model(8);
  int compared = 0, collisions = 0;
  for (int c = 0; c < 2000; ++c) {
    const double r = 0.5 + 4 * u(rng);
    std::vector<MovingObstacle> movers{RandomMover(rng), RandomMover(rng)};
    const World world(kBounds, r, {}, movers);
    const Pose2 start{30 + 40 * u(rng), 30 + 40 * u(rng), 2 * kPi * u(rng)};
    const WheelSpeeds w{20 * u(rng) - 10, 20 * u(rng) - 10};
    const double t0 = 20 * u(rng), dt = 3 * u(rng);
    if (!world.IsArcValid(start, w, dt, model)) continue;  // the bounds: not what this tests
    const int n = 4000;
    double sampled = std::numeric_limits<double>::infinity(), max_speed = 0;
    for (const auto& m : movers) {
      const auto track = testing::SimulateMover(m, kBounds, t0 + dt + 1);
      for (int k = 0; k <= n; ++k) {
        const double s = dt * k / n;
        const Vec2 p = model.Propagate(start, w, s).position();
        const Vec2 o = track.At(t0 + s);
        sampled = std::min(sampled, testing::SignedDistance({p.x - o.x, p.y - o.y}, m.shape) - r);
      }
      for (size_t k = 1; k < track.t.size(); ++k) {
        const double h = track.t[k] - track.t[k - 1];
        if (h > 0) {
          max_speed = std::max(max_speed, std::hypot(track.offset[k].x - track.offset[k - 1].x,
                                                     track.offset[k].y - track.offset[k - 1].y) /
                                              h);
        }
      }
    }
    const double gap =
        0.5 * (dt / n) * (max_speed + std::abs(DiffDriveModel::LinearSpeed(w))) + 1e-9;
    const bool valid = world.IsArcValidAt(start, t0, w, dt, model);
    ++compared;
    collisions += !valid;
    if (sampled <= -1e-9) {
      EXPECT_FALSE(valid) << "case " << c << ": a sample collides";
    }
    if (!valid) {
      EXPECT_LE(sampled, gap) << "case " << c << ": no sample comes near";
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(collisions, compared / 10);
}

TEST(WorldMoving, TheFirstContactTimeIsBracketedToWithin1e9) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(0, 1);
  int contacts = 0;
  for (int c = 0; c < 3000; ++c) {
    const double r = 0.5 + 5 * u(rng);
    const World world(kBounds, r, {}, {RandomMover(rng), RandomMover(rng)});
    const Pose2 a{r + (100 - 2 * r) * u(rng), r + (100 - 2 * r) * u(rng), 0};
    const Pose2 b{r + (100 - 2 * r) * u(rng), r + (100 - 2 * r) * u(rng), 0};
    const double t0 = 10 * u(rng), t1 = t0 + 8 * u(rng);
    const auto contact = world.FirstMoverContact(a, t0, b, t1);
    if (world.IsMotionValid(a, b)) {
      EXPECT_EQ(contact.mover < 0, world.IsMotionValidAt(a, t0, b, t1));
    }
    if (contact.mover < 0) continue;
    ++contacts;
    auto at = [&](double t) {
      const double f = (t - t0) / (t1 - t0);
      return Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0};
    };
    ASSERT_GE(contact.t, t0);
    ASSERT_LE(contact.t, t1);
    EXPECT_FALSE(world.IsMotionValidAt(a, t0, at(contact.t), contact.t));
    const double before = contact.t - 2e-9 * std::max(1.0, contact.t);
    if (before > t0) {
      EXPECT_TRUE(world.IsMotionValidAt(a, t0, at(before), before));
    }
  }
  EXPECT_GT(contacts, 500);
}

}  // namespace
}  // namespace planbench::geometry
