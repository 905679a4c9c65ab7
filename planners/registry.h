#pragma once
/// The planners of this folder, for bench/'s method registry.

#include <vector>

#include "geometry/method.h"

namespace planbench::planners {

/// Every planner this folder provides.
std::vector<geometry::MethodInfo> PlannerMethods();

}  // namespace planbench::planners
