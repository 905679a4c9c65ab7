#include "bench/python/lattice_policy_method.h"

#include <pybind11/numpy.h>

#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>

#include "learners/common/lattice_driver.h"
#include "learners/common/lattice_learning.h"
#include "learners/env/lattice_features.h"
#include "method/errors.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

using learners::LatticeMdp;

/// The action a policy returned, as an index in [0, n): an object Python reads as an integer
/// (operator.index: int, a NumPy integer, a 0-d integer array, a one-element integer tensor),
/// not a bool. ConfigError (ValueError) otherwise: a float is refused rather than rounded, so
/// that a policy returning Q-values or probabilities by mistake is told so.
int ReadDiscreteAction(const py::object& a, int n) {
  const auto fail = [&](const std::string& why) {
    return method::ConfigError("evaluate", 0,
                               "the policy must return an integer action in [0, " +
                                   std::to_string(n) + ") (an int or a NumPy integer); " + why);
  };
  if (PyBool_Check(a.ptr())) throw fail("it returned a bool");
  PyObject* index = PyNumber_Index(a.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    throw fail("it returned " + py::repr(a).cast<std::string>());
  }
  const py::object i = py::reinterpret_steal<py::object>(index);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow != 0 || v < 0 || v >= n) {
    throw fail("it returned " + py::repr(i).cast<std::string>());
  }
  return static_cast<int>(v);
}

/// The Python policy as a lattice agent: its greedy rollout is the lattice learners'
/// (GreedyRoller: from the start until the goal, a collision or a revisited state), each action
/// the policy's on make("lattice")'s observation of the state; training is the trainer's, fed
/// episode by episode into the learners' TrainingLog (LatticeLog).
class PolicyAgent : public learners::LatticeAgent {
 public:
  PolicyAgent(const geometry::Problem& problem, const LatticeMdp& mdp, long max_steps,
              py::object policy, py::object train, uint64_t seed)
      : mdp_(mdp),
        features_(problem, mdp, learners::FeatureOptions{}),
        roller_(mdp),
        obs_(features_.size()),
        max_steps_(max_steps),
        scene_(problem.scene_name),
        seed_(seed),
        policy_(std::move(policy)),
        train_(std::move(train)) {}

  void Train(learners::TrainingLog* log) override;
  const learners::Rollout& GreedyRollout() override {
    return roller_.Run([this](int s) { return Act(s); });
  }
  /// Unknown (the trainer's own): AfterTraining drops it from the record.
  double exploration_value() const override { return 0.0; }
  long max_episode_steps() const override { return max_steps_; }
  int observation_size() const { return features_.size(); }

 private:
  int Act(int state) {
    const auto col = features_.Of(state);
    // A fresh array per call: the policy may keep the observation it was given.
    py::array_t<float> obs(obs_size());
    std::memcpy(obs.mutable_data(), col.data(), sizeof(float) * col.size());
    return ReadDiscreteAction(policy_(obs), mdp_.num_actions());
  }
  py::ssize_t obs_size() const { return static_cast<py::ssize_t>(obs_); }

  const LatticeMdp& mdp_;
  learners::LatticeFeatures features_;
  learners::GreedyRoller roller_;
  size_t obs_;
  long max_steps_;
  std::string scene_;
  uint64_t seed_;
  py::object policy_, train_;
};

/// What a lattice trainer reports to: log.episode(return_, steps, reached_goal, collided=False)
/// records one training episode with the policy's greedy rollout after it (as
/// LatticeLearner::Train does after each of its episodes) and returns whether training must
/// stop. Shared with Python, which may keep it: once its run has ended it refuses every call.
struct LatticeLog {
  learners::TrainingLog* log;
  PolicyAgent* agent;

  const learners::TrainingLog& Live() const {
    if (log == nullptr) throw std::logic_error("this training log's run has ended");
    return *log;
  }
  bool Episode(double return_, long steps, bool reached_goal, bool collided) {
    if (Live().Done()) return true;
    if (steps < 0) throw method::ConfigError("evaluate", 0, "log.episode: steps must be >= 0");
    learners::EpisodeStats stats;
    stats.return_ = return_;
    stats.steps = static_cast<int>(steps);
    stats.reached_goal = reached_goal;
    stats.collided = collided;
    // The episode's time is taken before the greedy rollout, which is not training time.
    const double t = log->Elapsed();
    log->Record(stats, t, agent->GreedyRollout());
    return log->Done();
  }
};

void PolicyAgent::Train(learners::TrainingLog* log) {
  auto shared = std::make_shared<LatticeLog>(LatticeLog{log, this});
  try {
    train_(scene_, seed_, shared);
  } catch (...) {
    shared->log = nullptr;
    throw;
  }
  shared->log =
      nullptr;  // the trainer may keep it: later calls raise instead of reading freed state
}

/// The lattice driver's parts for a Python policy: no file (nothing is loaded or saved), the
/// agent made on the driver's MDP, and given() when there is no trainer.
class PolicyParts : public learners::LatticeSolveParts {
 public:
  PolicyParts(const geometry::Problem& problem, long max_episode_steps, py::object policy,
              py::object train, uint64_t seed)
      : problem_(problem),
        max_episode_steps_(max_episode_steps),
        policy_(std::move(policy)),
        train_(std::move(train)),
        seed_(seed) {}

  learners::LatticeAgent* MakeAgent(const LatticeMdp& mdp, learners::Clock::time_point /*t0*/,
                                    method::MethodResult* /*result*/) override {
    const long cap = max_episode_steps_ > 0 ? max_episode_steps_ : mdp.lattice().num_states();
    return agent_ = &agent_storage_.emplace(problem_, mdp, cap, policy_, train_, seed_);
  }
  learners::PolicyFileAdapter& policy_file() override {
    throw std::logic_error("a Python policy has no policy file");
  }
  void RecordSetup(learners::Clock::time_point /*t0*/, method::MethodResult* result) override {
    result->extra["observation_size"] = agent_storage_->observation_size();
  }
  bool given() const override { return train_.is_none(); }
  void AfterGiven(method::MethodResult* result) override {
    learners::AppendNote("a Python policy, evaluated without training", result);
  }
  void AfterTraining(method::MethodResult* result) override {
    result->extra.erase("final_exploration");  // the trainer's own, not reported to the log
  }

 private:
  const geometry::Problem& problem_;
  long max_episode_steps_;
  py::object policy_, train_;
  uint64_t seed_;
  std::optional<PolicyAgent> agent_storage_;
};

}  // namespace

LatticePolicyMethod::LatticePolicyMethod(py::object policy, py::object train,
                                         const py::dict& settings)
    : policy_(std::move(policy)), train_(std::move(train)) {
  auto& p = params();
  ConfigureLattice(settings, &options_, &p, &choice_);
  p.Declare("preset", &choice_.preset, "the lattice preset: tabular | network",
            {"tabular", "network"});
  p.Declare("condition", &choice_.condition, "Table 1's condition the MDP started from",
            {"M1", "M2", "M3", "M4", "M5", "M6"});
  p.Declare("env", &env_, "the environment the policy acts in", {"lattice"});
}

method::Capabilities LatticePolicyMethod::capabilities() const {
  method::Capabilities c;
  c.learns = !train_.is_none();
  return c;
}

method::MethodResult LatticePolicyMethod::Solve(const geometry::Problem& problem,
                                                const method::Budget& budget, uint64_t seed) {
  PolicyParts parts(problem, options_.episodes.max_episode_steps, policy_, train_, seed);
  static const std::string kNone;
  const learners::LatticeSolveConfig config{options_, kNone, kNone, {}};
  return learners::SolveOnLattice(problem, budget, config, parts);
}

void BindLatticeTrainingLog(py::module_& m) {
  py::class_<LatticeLog, std::shared_ptr<LatticeLog>>(
      m, "LatticeTrainingLog",
      "what a lattice trainer reports its episodes to (planbench.evaluate, env='lattice')")
      .def("episode", &LatticeLog::Episode, py::arg("return_"), py::arg("steps"),
           py::arg("reached_goal"), py::arg("collided") = false,
           "records one training episode and the policy's greedy rollout after it; returns "
           "whether training must stop now (the convergence rule held, or the budget ran out)")
      .def_property_readonly("done", [](const LatticeLog& t) { return t.Live().Done(); })
      .def_property_readonly("episodes", [](const LatticeLog& t) { return t.Live().episodes(); })
      .def_property_readonly("elapsed_s", [](const LatticeLog& t) { return t.Live().Elapsed(); })
      .def_property_readonly("converged", [](const LatticeLog& t) { return t.Live().converged(); });
}

}  // namespace planbench::python
