#pragma once
// What the tests need to know of a sanitizer build (scripts/test --sanitize LIST): wall-clock
// budgets that a release build meets with room to spare are several times too short there.

namespace planbench::testing {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PLANBENCH_TESTS_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define PLANBENCH_TESTS_SANITIZED 1
#endif
#endif

/// The factor by which a test stretches a wall-clock budget and its slack: 1 in a normal build;
/// 6 under AddressSanitizer or ThreadSanitizer, where OMPL's planners (an allocation a state)
/// run several times slower (with full allocation stacks, SST's first solution on P1 took more
/// than its 2 s). Only tests that time a planner against the clock use it; a test of a result
/// (a path, a status) keeps its release budget.
#ifdef PLANBENCH_TESTS_SANITIZED
constexpr double kWallClockScale = 6.0;
#else
constexpr double kWallClockScale = 1.0;
#endif

}  // namespace planbench::testing
