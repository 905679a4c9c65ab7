#include "learners/registry.h"

#include "learners/ddpg/ddpg_method.h"
#include "learners/dqn/dqn_method.h"
#include "learners/tabular/q_learning.h"

namespace planbench::learners {

std::vector<geometry::MethodInfo> LearnerMethods() {
  return {QLearningInfo(), DqnInfo(), DdqnInfo(), PdqnInfo(), DdpgInfo()};
}

}  // namespace planbench::learners
