#include "learners/registry.h"

#include "learners/tabular/q_learning.h"

namespace planbench::learners {

std::vector<geometry::MethodInfo> LearnerMethods() { return {QLearningInfo()}; }

}  // namespace planbench::learners
