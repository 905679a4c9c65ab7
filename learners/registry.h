#pragma once
/// The learners of this folder, for bench/'s method registry.

#include <vector>

#include "method/method.h"

namespace planbench::learners {

/// Every learner this folder provides.
std::vector<method::MethodInfo> LearnerMethods();

}  // namespace planbench::learners
