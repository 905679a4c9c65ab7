#include "planners/registry.h"

namespace planbench::planners {

std::vector<geometry::MethodInfo> PlannerMethods() { return {}; }

}  // namespace planbench::planners
