#include "learners/registry.h"

#include "learners/a3c/a3c_method.h"
#include "learners/ddpg/ddpg_method.h"
#include "learners/dqn/dqn_method.h"
#include "learners/hrl/hrl_method.h"
#include "learners/tabular/q_learning.h"

namespace planbench::learners {

std::vector<method::MethodInfo> LearnerMethods() {
  // Each info carries its method's default time limit (MethodInfo::default_time_limit_s).
  return {QLearningInfo(), DqnInfo(), DdqnInfo(), PdqnInfo(), A3cInfo(), DdpgInfo(), HrlDdpgInfo()};
}

}  // namespace planbench::learners
