#include "maps/generator.h"

#include <gtest/gtest.h>

#include <cstring>

#include "geometry/world.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {

// FNV-1a over the bits of every obstacle's numbers, the start's x and the goal's y.
void Mix(uint64_t* h, double d) {
  uint64_t b;
  std::memcpy(&b, &d, 8);
  for (int i = 0; i < 8; ++i) {
    *h ^= (b >> (8 * i)) & 0xff;
    *h *= 1099511628211ull;
  }
}

uint64_t Digest(const Scene& s, uint64_t h) {
  for (const auto& o : s.obstacles) {
    if (const auto* b = std::get_if<geometry::Box>(&o)) {
      for (double d : {b->x_min, b->y_min, b->x_max, b->y_max}) Mix(&h, d);
    }
    if (const auto* c = std::get_if<geometry::Circle>(&o)) {
      for (double d : {c->cx, c->cy, c->r}) Mix(&h, d);
    }
  }
  Mix(&h, s.start.x);
  Mix(&h, s.goal.y);
  return h;
}

TEST(Generator, WithoutMoversEveryGeneratedSceneIsTheOneItWasBitForBit) {
  // The digest of seeds 1-40 with the default options, computed with main's generator before
  // movers existed (46e1a87).
  uint64_t h = 1469598103934665603ull;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const Scene s = GenerateRandomScene(seed);
    EXPECT_TRUE(s.moving.empty());
    h = Digest(s, h);
  }
  EXPECT_EQ(h, 0x6f4b79ee625de353ull);
}

TEST(Generator, MoversLeaveTheStaticSceneAsItWasAndKeepOffTheStart) {
  for (const MoverPattern pattern : {MoverPattern::kLine, MoverPattern::kBounce}) {
    RandomSceneOptions o;
    o.num_movers = 6;
    o.mover_speed_min = 3;
    o.mover_speed_max = 8;
    o.mover_pattern = pattern;
    for (uint64_t seed = 1; seed <= 30; ++seed) {
      const Scene s = GenerateRandomScene(seed, o);
      const Scene plain = GenerateRandomScene(seed);
      EXPECT_EQ(Digest(s, 0), Digest(plain, 0));
      ASSERT_EQ(s.moving.size(), 6u);
      const auto world = s.BuildWorld();
      EXPECT_TRUE(world->IsValidAt(s.start, 0.0)) << seed;
      for (const auto& m : s.moving) {
        const auto& c = std::get<geometry::Circle>(m.shape);
        EXPECT_GE(c.r, o.mover_radius_min);
        EXPECT_LE(c.r, o.mover_radius_max);
        const double speed = m.has_waypoints ? m.speed : std::hypot(m.velocity.x, m.velocity.y);
        EXPECT_GE(speed, 3 - 1e-12);
        EXPECT_LE(speed, 8 + 1e-12);
        EXPECT_EQ(m.has_waypoints, pattern == MoverPattern::kLine);
        if (m.has_waypoints) {
          EXPECT_EQ(m.mode, geometry::MoverMode::kLoop);
          EXPECT_EQ(m.waypoints[0].x, c.cx);  // the first waypoint is the disc's centre
          EXPECT_EQ(m.waypoints[0].y, c.cy);
          // Its line joins two points of the bounds' edge.
          for (size_t k = 1; k < m.waypoints.size(); ++k) {
            const auto& p = m.waypoints[k];
            EXPECT_TRUE(p.x == 0 || p.y == 0 || p.x == o.width || p.y == o.height);
          }
        } else {
          EXPECT_TRUE(m.bounce);
        }
      }
      // Seeded like the rest: the same seed gives the same movers.
      const Scene again = GenerateRandomScene(seed, o);
      ASSERT_EQ(again.moving.size(), s.moving.size());
      for (size_t i = 0; i < s.moving.size(); ++i) {
        EXPECT_EQ(std::get<geometry::Circle>(again.moving[i].shape).cx,
                  std::get<geometry::Circle>(s.moving[i].shape).cx);
      }
    }
  }
}

TEST(Generator, BadMoverOptionsAreRefusedNamingTheField) {
  RandomSceneOptions o;
  o.num_movers = -1;
  EXPECT_NE(o.Validate().find("num_movers"), std::string::npos);
  o.num_movers = 2;
  o.mover_speed_min = 0;
  EXPECT_NE(o.Validate().find("mover_speed"), std::string::npos);
  o.mover_speed_min = 5;
  o.mover_speed_max = 4;
  EXPECT_NE(o.Validate().find("mover_speed"), std::string::npos);
  o.mover_speed_max = 6;
  o.mover_radius_max = 150;
  EXPECT_NE(o.Validate().find("mover_radius"), std::string::npos);
  EXPECT_THROW(GenerateRandomScene(1, o), method::ConfigError);
}

}  // namespace
}  // namespace planbench::maps
