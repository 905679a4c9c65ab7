#pragma once
/// Path metrics of CONTRACTS.md, computed from the path alone (and the World for clearance).

#include "geometry/pose.h"
#include "geometry/problem.h"

namespace planbench::geometry {

class World;

/// Sum of the Euclidean lengths of the segments.
double PathLength(const Path& path);

/// Number of segments (poses minus one; 0 for an empty or single-pose path).
int PathSteps(const Path& path);

/// Sum of absolute heading changes between consecutive segments, radians. Headings come from
/// the segments' directions; zero-length segments carry no heading and are skipped.
double TotalCorner(const Path& path);

/// Smallest World::ObstacleClearance along the path (distance from the robot disc to the
/// nearest obstacle; the bounds, which a valid disc may touch, do not count): at every pose and
/// along every segment, sampled at a tenth of the robot radius (exact at the poses, within that
/// resolution between them). +infinity in a world without obstacles.
double MinClearance(const World& world, const Path& path);

/// Every pose valid and every segment a valid straight motion.
bool IsCollisionFree(const World& world, const Path& path);

/// How a path measures up to the run record's promise (CONTRACTS.md): it starts at the start
/// (within 1e-6), ends within the goal tolerance, and is collision-free in the problem's World.
struct SolutionPathCheck {
  bool starts_at_start = false;
  bool reaches_goal = false;
  bool collision_free = false;
  /// All three: the path may be returned (and recorded) as a solution.
  bool valid() const { return starts_at_start && reaches_goal && collision_free; }
};

/// Checks `path` against `problem`; an empty path passes nothing.
SolutionPathCheck CheckSolutionPath(const Problem& problem, const Path& path);

}  // namespace planbench::geometry
