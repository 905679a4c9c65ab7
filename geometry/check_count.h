#pragma once
/// The work both families of methods spend: collision queries. Every call of World::IsValid,
/// World::IsMotionValid and World::IsArcValid counts one, on whichever thread makes it (the end
/// poses that a motion check tests inside it are not counted again), and so does each check
/// against moving obstacles (IsValidAt, IsMotionValidAt, IsArcValidAt: through the static check
/// each makes first); clearance queries and ray casts are not validity checks and are not
/// counted. The equal-work curves (results/
/// budget_curves.h) put planners and learners on this axis.

#include <cstdint>

namespace planbench::geometry {

/// The collision checks this process has made so far, on all its threads. A run's count is the
/// difference of two readings. Each thread counts in a slot of its own (no shared cache line in
/// the hot path); a reading sums the slots under a lock.
uint64_t CollisionChecks();

namespace internal {
/// Counts one check on the calling thread (World's validity queries call it).
void CountCollisionCheck();
}  // namespace internal

}  // namespace planbench::geometry
