#include "learners/common/convergence_params.h"

namespace planbench::learners {

void DeclareTrajectoryConvergence(method::ParamSet& p, TrajectoryConvergenceOptions* o) {
  p.Declare("convergence_window", &o->window,
            "K: converged when K consecutive noise-free rollouts reach the goal with lengths "
            "within convergence_tolerance",
            method::IntWithin(1, 100000));
  p.Declare("convergence_tolerance", &o->tolerance,
            "relative change of the rollout's length allowed within the K",
            method::WithinOpen(0.0, 1.0));
  p.Declare("eval_interval", &o->eval_interval,
            "training episodes between noise-free evaluation rollouts",
            method::IntWithin(1, 100000));
}

}  // namespace planbench::learners
