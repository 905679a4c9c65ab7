#include "learners/registry.h"

#include "learners/a3c/a3c_method.h"
#include "learners/ddpg/ddpg_method.h"
#include "learners/dqn/dqn_method.h"
#include "learners/hrl/hrl_method.h"
#include "learners/tabular/q_learning.h"

namespace planbench::learners {

std::vector<geometry::MethodInfo> LearnerMethods() {
  std::vector<geometry::MethodInfo> methods = {
      QLearningInfo(), DqnInfo(), DdqnInfo(), PdqnInfo(), A3cInfo(), DdpgInfo(), HrlDdpgInfo()};
  // The deep learners train for seconds on P1 (dqn 4.2 s, ddqn 2.6 s, pdqn 0.7 s on a 2-core
  // machine at load 12; ddpg 5-35 s): `plan` gives them room so that its default does
  // not read as failure.
  for (auto& m : methods) {
    if (m.name != "q-learning") m.default_time_limit_s = m.name == "ddpg" ? 30.0 : 15.0;
  }
  return methods;
}

}  // namespace planbench::learners
