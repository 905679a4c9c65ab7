#pragma once
/// The parameters of the trajectory convergence rule (convergence.h), as every method that
/// trains on the continuous drive declares them: ddpg, and a Python policy's `evaluate`.

#include "learners/common/convergence.h"
#include "method/params.h"

namespace planbench::learners {

/// Declares convergence_window, convergence_tolerance and eval_interval on `p`, bound to `o`.
void DeclareTrajectoryConvergence(method::ParamSet& p, TrajectoryConvergenceOptions* o);

}  // namespace planbench::learners
