#include "maps/lattice.h"

#include <gtest/gtest.h>

#include "geometry/world.h"
#include "maps/generator.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "support/exact_geometry.h"

namespace planbench::maps {
namespace {

geometry::Problem Load(const char* name, std::shared_ptr<const geometry::World>* world) {
  const Scene s = LoadScene(name);
  *world = s.BuildWorld();
  return s.MakeProblem(*world);
}

TEST(Lattice, PaperLatticeIsFortyByForty) {
  std::shared_ptr<const geometry::World> world;
  const Lattice lattice(Load("P1", &world));
  EXPECT_EQ(lattice.nx(), 40);
  EXPECT_EQ(lattice.ny(), 40);
  EXPECT_EQ(lattice.start_cell(), lattice.Cell(1, 1));
  EXPECT_EQ(lattice.goal_cell(), lattice.Cell(1, 39));
  EXPECT_FALSE(lattice.IsState(lattice.Cell(0, 0)));  // the disc would leave the bounds
  EXPECT_TRUE(lattice.IsState(lattice.Cell(1, 1)));
  int states = 0;
  for (int c = 0; c < lattice.num_cells(); ++c) {
    const auto p = lattice.Point(c);
    EXPECT_EQ(lattice.IsState(c), world->IsValid(p));
    states += lattice.IsState(c);
  }
  EXPECT_EQ(states, lattice.num_states());
}

TEST(Lattice, MovesAgreeWithAnExactSweep) {
  for (const char* name : {"P1", "P2", "P3"}) {
    std::shared_ptr<const geometry::World> world;
    const auto problem = Load(name, &world);
    for (int step : {1, 3}) {
      const Lattice lattice(problem, {step});
      for (int c = 0; c < lattice.num_cells(); ++c) {
        if (!lattice.IsState(c)) continue;
        for (int d = 0; d < Lattice::kDirections; ++d) {
          const int32_t to = lattice.Move(c, d);
          if (to == Lattice::kBlocked) continue;
          // A landing cell lies on the ray, at most `step` units away, and is the goal when short.
          const int di = lattice.I(to) - lattice.I(c), dj = lattice.J(to) - lattice.J(c);
          const int m = std::max(std::abs(di), std::abs(dj));
          ASSERT_EQ(di, m * Lattice::kDx[d]);
          ASSERT_EQ(dj, m * Lattice::kDy[d]);
          ASSERT_TRUE(m == step || lattice.IsGoal(to));
          ASSERT_TRUE(testing::ExactSegmentFree(lattice.Point(c), lattice.Point(to), 5.0,
                                                world->bounds(), world->obstacles()))
              << name << " " << c << " dir " << d;
        }
      }
    }
  }
}

TEST(Lattice, BlockedMovesReallyCollide) {
  std::shared_ptr<const geometry::World> world;
  const Lattice lattice(Load("P1", &world), {1});
  int blocked = 0;
  for (int c = 0; c < lattice.num_cells(); ++c) {
    if (!lattice.IsState(c)) continue;
    for (int d = 0; d < Lattice::kDirections; ++d) {
      if (lattice.Move(c, d) != Lattice::kBlocked) continue;
      const int i = lattice.I(c) + Lattice::kDx[d], j = lattice.J(c) + Lattice::kDy[d];
      if (i < 0 || j < 0 || i >= 40 || j >= 40) continue;
      ++blocked;
      EXPECT_FALSE(testing::ExactSegmentFree(lattice.Point(c), lattice.Point(lattice.Cell(i, j)),
                                             5.0, world->bounds(), world->obstacles()));
    }
  }
  EXPECT_GT(blocked, 100);
}

TEST(Lattice, LongMoveStopsAtTheGoal) {
  std::shared_ptr<const geometry::World> world;
  const Lattice lattice(Load("P1", &world), {3});
  // From (1, 37) three units north would be (1, 40), off the lattice; the goal (1, 39) is passed.
  EXPECT_EQ(lattice.Move(lattice.Cell(1, 37), 2), lattice.goal_cell());
  EXPECT_EQ(lattice.Move(lattice.Cell(1, 38), 2), lattice.goal_cell());
  // From the start, three units east lands at (4, 1).
  EXPECT_EQ(lattice.Move(lattice.start_cell(), 0), lattice.Cell(4, 1));
  // West from the start leaves the bounds.
  EXPECT_EQ(lattice.Move(lattice.start_cell(), 4), Lattice::kBlocked);
}

TEST(Generator, SameSeedSameSceneAndConnected) {
  const Scene a = GenerateRandomScene(17), b = GenerateRandomScene(17), c = GenerateRandomScene(18);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  const auto& ba = std::get<geometry::Box>(a.obstacles[0]);
  const auto& bb = std::get<geometry::Box>(b.obstacles[0]);
  EXPECT_EQ(ba.x_min, bb.x_min);
  EXPECT_EQ(ba.y_max, bb.y_max);
  EXPECT_NE(std::get<geometry::Box>(c.obstacles[0]).x_min, ba.x_min);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Scene s = GenerateRandomScene(seed);
    const auto world = s.BuildWorld();
    EXPECT_TRUE(world->IsValid(s.start));
    EXPECT_TRUE(world->IsValid(s.goal));
    const Lattice lattice(s.MakeProblem(world));
    EXPECT_GE(lattice.start_cell(), 0);
    EXPECT_GE(lattice.goal_cell(), 0);
  }
  RandomSceneOptions bad;
  bad.min_size = -1;
  EXPECT_THROW(GenerateRandomScene(1, bad), method::ConfigError);
}

}  // namespace
}  // namespace planbench::maps
