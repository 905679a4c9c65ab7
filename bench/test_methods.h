#pragma once
/// Methods that exist to test the harness itself: a trivial planner, and methods that crash,
/// hang or exhaust memory, to prove that the runner isolates every run. bench::AllMethods()
/// lists them only when the environment variable PLANBENCH_TEST_METHODS=1 is set.

#include <vector>

#include "method/method.h"

namespace planbench::bench {

/// test-straight, test-crash, test-hang, test-hog, test-transfer.
std::vector<method::MethodInfo> TestMethods();

/// Whether PLANBENCH_TEST_METHODS=1 is set.
bool TestMethodsEnabled();

}  // namespace planbench::bench
