#pragma once
/// What the child process of one run (or one training) of `planbench run` does, and the
/// identities its records carry. The runner forks a child per run (bench/run_pool.h); the child
/// limits itself, runs, sends its record down a pipe and leaves with _exit.

#include <sys/types.h>

#include <string>
#include <vector>

#include "bench/experiment.h"
#include "bench/record.h"
#include "geometry/problem.h"

namespace planbench::bench {

/// A run's identity; a run that loads a training's policy has the file in its parameters.
RunSpec SpecOf(const Experiment& x, const PlannedRun& run, const std::string& out_dir);

/// A training's identity: its scene is the train set's name.
RunSpec TrainingSpecOf(const Experiment& x, const PlannedTraining& t);

/// The names of the scenes a training trains on, in the train set's order.
std::vector<std::string> TrainSceneNames(const Experiment& x, const PlannedTraining& t);

/// The child of a training: builds the method, trains on the set's problems, saves the policy
/// and sends the training record down `record_fd`; its output goes to `output_fd`. `parent` is
/// the runner's pid (a child whose runner is already gone leaves at once).
[[noreturn]] void TrainChild(const Experiment& x, const PlannedTraining& t,
                             const std::vector<geometry::Problem>& problems,
                             const std::string& out_dir, int record_fd, int output_fd,
                             pid_t parent);

/// The child of a query run: builds the method (with its training's policy when it has one),
/// solves and sends the record down `record_fd`, as TrainChild.
[[noreturn]] void RunChild(const Experiment& x, const PlannedRun& run,
                           const geometry::Problem& problem, const std::string& out_dir,
                           int record_fd, int output_fd, pid_t parent);

}  // namespace planbench::bench
