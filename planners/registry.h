#pragma once
/// The planners of this folder, for bench/'s method registry.

#include <vector>

#include "method/method.h"

namespace planbench::planners {

/// Every planner this folder provides.
std::vector<method::MethodInfo> PlannerMethods();

}  // namespace planbench::planners
