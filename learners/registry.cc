#include "learners/registry.h"

#include "learners/a3c/a3c_method.h"
#include "learners/dqn/dqn_method.h"
#include "learners/tabular/q_learning.h"

namespace planbench::learners {

std::vector<geometry::MethodInfo> LearnerMethods() {
  return {QLearningInfo(), DqnInfo(), DdqnInfo(), PdqnInfo(), A3cInfo()};
}

}  // namespace planbench::learners
