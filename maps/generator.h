#pragma once
/// Seeded random scenes: reproducible from their seed, start and goal connected on the lattice.

#include <cstdint>
#include <string>

#include "maps/scene.h"

namespace planbench::maps {

/// What a random scene holds; every field has a default and Validate() names a bad one.
/// The most obstacles of each kind a generated scene may ask for.
constexpr int kMaxGeneratedObstacles = 10000;
/// The most draws a generated scene may ask for.
constexpr int kMaxGeneratedAttempts = 1000;
/// The largest lattice of a generated scene (every draw builds it): 256 x 256 points.
constexpr long kMaxGeneratedLatticePoints = 1L << 16;
/// The most work all draws of one generated scene may do together, counted as the obstacles
/// each draw builds into its world plus the lattice points of each lattice it builds (a unit
/// costs 0.25-2 us in a release build, 10-40 times that under the fuzzers' sanitizers). A draw
/// that would pass it is not made, and the scene fails with a message that says so. Without it,
/// 1000 draws of 20000 obstacles or of a 256 x 256 lattice took 15-18 s; now any generation
/// ends within about 0.3 s. The defaults (9 obstacles, a 40 x 40 lattice) may make 81 draws;
/// seeds 1-2000 need at most 8.
constexpr long kMaxGeneratedWork = 1L << 17;

/// How generated movers move (DynaBARN, Nair et al. 2022: discs on straight lines, or bouncing).
enum class MoverPattern {
  kLine,    ///< to and fro (loop) on a straight line between two random points of the bounds' edge
  kBounce,  ///< at a constant velocity in a random direction, reflecting off the bounds
};

/// The most movers a generated scene may ask for.
constexpr int kMaxGeneratedMovers = 1000;

struct RandomSceneOptions {
  double width = 200.0, height = 200.0;
  geometry::Robot robot{5.0, 8.0, 10.0};
  double lattice_spacing = 5.0;
  int num_boxes = 6;
  int num_circles = 3;
  double min_size = 10.0, max_size = 50.0;  ///< box side lengths and circle diameters
  geometry::Vec2 start{5.0, 5.0};
  geometry::Vec2 goal{195.0, 195.0};
  double goal_tolerance = 2.5;
  int max_attempts = 1000;  ///< obstacle draws before giving up (and draws of each mover)
  /// Moving discs, drawn after the static scene from their own stream of the same seed, so the
  /// static part is the same with or without them (and num_movers = 0 changes nothing).
  int num_movers = 0;
  double mover_speed_min = 2.5, mover_speed_max = 10.0;   ///< world units per second
  double mover_radius_min = 3.0, mover_radius_max = 6.0;  ///< world units
  MoverPattern mover_pattern = MoverPattern::kLine;

  std::string Validate() const;
};

/// Draws obstacles until start and goal are valid and connected by 8-direction unit moves on
/// the lattice, then num_movers movers, each redrawn until it keeps off the start at t = 0 (and
/// within geometry::kMaxMoverBreakpointRate). The
/// same seed gives the same scene. Throws method::ConfigError on bad options
/// or when no connected scene is found in max_attempts draws or within kMaxGeneratedWork.
Scene GenerateRandomScene(uint64_t seed, const RandomSceneOptions& options = {});

}  // namespace planbench::maps
