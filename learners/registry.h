#pragma once
/// The learners of this folder, for bench/'s method registry.

#include <vector>

#include "geometry/method.h"

namespace planbench::learners {

/// Every learner this folder provides.
std::vector<geometry::MethodInfo> LearnerMethods();

}  // namespace planbench::learners
