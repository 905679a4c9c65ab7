#include "learners/registry.h"

namespace planbench::learners {

std::vector<geometry::MethodInfo> LearnerMethods() { return {}; }

}  // namespace planbench::learners
