// One environment from Python (planbench.make): ddpg's drive MDP and the lattice MDP, each step
// one call that returns Gymnasium's tuple, and a C++ reference rollout of each for the
// equivalence tests.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "bench/python/envs.h"
#include "geometry/world.h"
#include "method/errors.h"
#include "method/params.h"

namespace py = pybind11;

namespace planbench::python {

using learners::DriveEnv;
using learners::DriveOutcome;

const char* ReasonName(int outcome) {
  switch (outcome) {
    case kGoal:
      return "goal";
    case kCollision:
      return "collision";
    case kTimeLimit:
      return "time_limit";
    default:
      return "";
  }
}

learners::DriveEnvOptions DriveOptions(const py::dict& params) {
  learners::DriveEnvOptions o;
  method::ParamSet p;
  o.Declare(p);
  for (const auto& [k, v] : SettingsText(params)) {
    const std::string bad = p.Set(k, v);
    if (!bad.empty()) throw method::ConfigError("", 0, "drive: " + bad);
  }
  const std::string invalid = o.Validate();
  if (!invalid.empty()) throw method::ConfigError("", 0, "drive: " + invalid);
  return o;
}

std::unique_ptr<DriveEnv> MakeDriveEnv(const ScenePtr& scene,
                                       const learners::DriveEnvOptions& options) {
  if (!scene->scene.has_query) {
    throw method::ConfigError(scene->scene.source, 0,
                              "this map has no start and goal: give start= and goal=");
  }
  auto env = std::make_unique<DriveEnv>(scene->problem, options);
  if (options.distance == learners::DistanceKind::kGeodesic && !env->GoalReachable()) {
    throw method::ConfigError("", 0,
                              "drive: no lattice path from the start to the goal "
                              "(distance=geodesic; distance=euclidean needs none)");
  }
  return env;
}

void ConfigureLattice(const py::dict& settings, learners::LatticeLearnerOptions* options,
                      method::ParamSet* params, LatticeChoice* choice) {
  using learners::Condition;
  py::dict rest;
  std::string condition;
  for (const auto& [k, v] : settings) {
    const std::string key = py::str(k).cast<std::string>();
    if (key == "preset") {
      choice->preset = SettingText(v);
    } else if (key == "condition") {
      condition = SettingText(v);
    } else {
      rest[k] = v;
    }
  }
  const std::string& preset = choice->preset;
  if (preset != "tabular" && preset != "network") {
    throw method::ConfigError("", 0, "lattice: preset expects one of: tabular, network");
  }
  static const char* kConditions[] = {"M1", "M2", "M3", "M4", "M5", "M6"};
  int c = condition.empty() ? (preset == "network" ? 3 : 0) : -1;
  for (int i = 0; i < 6 && c < 0; ++i) {
    if (condition == kConditions[i]) c = i;
  }
  if (c < 0) throw method::ConfigError("", 0, "lattice: condition expects one of: M1, ..., M6");
  choice->condition = kConditions[c];
  *options = preset == "network" ? learners::NetworkLearnerPreset(static_cast<Condition>(c))
                                 : learners::ConditionPreset(static_cast<Condition>(c));
  options->Declare(*params, {false, false});
  for (const auto& [k, v] : SettingsText(rest)) {
    const std::string bad = params->Set(k, v);
    if (!bad.empty()) throw method::ConfigError("", 0, "lattice: " + bad);
  }
  const std::string invalid = options->Validate();
  if (!invalid.empty()) throw method::ConfigError("", 0, "lattice: " + invalid);
}

std::shared_ptr<const LatticeSetup> MakeLattice(const ScenePtr& scene, const py::dict& params) {
  auto s = std::make_shared<LatticeSetup>();
  method::ParamSet p;
  LatticeChoice choice;
  ConfigureLattice(params, &s->options, &p, &choice);
  s->mdp = std::make_unique<learners::LatticeMdp>(scene->problem, s->options.mdp);
  if (s->mdp->start_state() < 0) {
    throw method::ConfigError("", 0, "lattice: no lattice point near enough to the start");
  }
  s->features = std::make_unique<learners::LatticeFeatures>(scene->problem, *s->mdp,
                                                            learners::FeatureOptions{});
  const long cap = s->options.episodes.max_episode_steps;
  s->max_steps = cap > 0 ? cap : s->mdp->lattice().num_states();
  return s;
}

int LatticeState::Step(const LatticeSetup& setup, int action, double* reward) {
  const auto& tr = setup.mdp->Step(state, action);
  *reward = tr.reward;
  ++steps;
  if (tr.outcome == learners::LatticeMdp::kGoal) {
    state = tr.next;
    return kGoal;
  }
  if (tr.outcome == learners::LatticeMdp::kCollision) return kCollision;
  state = tr.next;
  return steps >= setup.max_steps ? kTimeLimit : kMoving;
}

namespace {

int DriveOutcomeCode(DriveOutcome o) {
  switch (o) {
    case DriveOutcome::kGoal:
      return kGoal;
    case DriveOutcome::kCollision:
      return kCollision;
    case DriveOutcome::kTimeLimit:
      return kTimeLimit;
    default:
      return kMoving;
  }
}

using ActionArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The info of a step: empty while the episode goes on, is_success and reason at its end.
py::dict EndInfo(int outcome) {
  py::dict info;
  if (outcome != kMoving) {
    info["is_success"] = outcome == kGoal;
    info["reason"] = ReasonName(outcome);
  }
  return info;
}

/// ddpg's environment, one episode at a time.
class DriveCore {
 public:
  DriveCore(ScenePtr scene, const py::dict& params)
      : scene_(std::move(scene)), env_(MakeDriveEnv(scene_, DriveOptions(params))) {}

  py::array_t<float> Reset() {
    env_->Reset();
    done_ = false;
    return Observe();
  }
  py::tuple Step(const ActionArray& action) {
    if (action.size() != 2) throw method::ConfigError("", 0, "drive: an action is 2 numbers");
    const double a[2] = {action.data()[0], action.data()[1]};
    if (!std::isfinite(a[0]) || !std::isfinite(a[1])) {
      throw method::ConfigError("", 0, "drive: the action must be finite");
    }
    if (done_) throw std::logic_error("step() after the episode ended: call reset() first");
    const auto step = env_->Step(a);
    const int outcome = DriveOutcomeCode(step.outcome);
    done_ = outcome != kMoving;
    return py::make_tuple(Observe(), step.reward, step.terminal(), outcome == kTimeLimit,
                          EndInfo(outcome));
  }
  py::array_t<float> Observe() const {
    py::array_t<float> obs(env_->observation_size());
    env_->Observe(obs.mutable_data());
    return obs;
  }
  const DriveEnv& env() const { return *env_; }

 private:
  ScenePtr scene_;
  std::unique_ptr<DriveEnv> env_;
  bool done_ = false;
};

/// The lattice MDP, one episode at a time; the observation is the DQN family's state features.
class LatticeCore {
 public:
  LatticeCore(ScenePtr scene, const py::dict& params)
      : scene_(std::move(scene)), setup_(MakeLattice(scene_, params)) {}

  py::tuple Reset() {
    s_ = {setup_->mdp->start_state(), 0};
    done_ = false;
    py::dict info;
    info["state"] = s_.state;
    return py::make_tuple(Observe(), info);
  }
  py::tuple Step(long action) {
    if (action < 0 || action >= setup_->mdp->num_actions()) {
      throw method::ConfigError("", 0,
                                "lattice: action " + std::to_string(action) + " not in [0, " +
                                    std::to_string(setup_->mdp->num_actions()) + ")");
    }
    if (done_) throw std::logic_error("step() after the episode ended: call reset() first");
    double reward = 0.0;
    const int outcome = s_.Step(*setup_, static_cast<int>(action), &reward);
    done_ = outcome != kMoving;
    py::dict info = EndInfo(outcome);
    info["state"] = s_.state;
    return py::make_tuple(Observe(), reward, outcome == kGoal || outcome == kCollision,
                          outcome == kTimeLimit, info);
  }
  py::array_t<float> Observe() const {
    const auto col = setup_->features->Of(s_.state);
    py::array_t<float> obs(col.size());
    std::memcpy(obs.mutable_data(), col.data(), sizeof(float) * col.size());
    return obs;
  }
  const LatticeSetup& setup() const { return *setup_; }
  const LatticeState& state() const { return s_; }

 private:
  ScenePtr scene_;
  std::shared_ptr<const LatticeSetup> setup_;
  LatticeState s_;
  bool done_ = false;
};

/// The C++ loop of ddpg's rollouts (DdpgAgent::Rollout) on given actions: observations,
/// rewards, outcomes and poses, to compare with what Python's env returns.
py::dict DriveReference(const ScenePtr& scene, const py::dict& params, const ActionArray& actions) {
  auto env = MakeDriveEnv(scene, DriveOptions(params));
  const py::ssize_t n = actions.shape(0), d = env->observation_size();
  std::vector<float> obs(static_cast<size_t>(d) * (n + 1));
  std::vector<double> rewards, poses;
  std::vector<int> outcomes;
  env->Reset();
  env->Observe(obs.data());
  auto pose = [&] { poses.insert(poses.end(), {env->pose().x, env->pose().y, env->pose().theta}); };
  pose();
  for (py::ssize_t i = 0; i < n; ++i) {
    const double a[2] = {actions.at(i, 0), actions.at(i, 1)};
    const auto step = env->Step(a);
    env->Observe(obs.data() + d * (i + 1));
    rewards.push_back(step.reward);
    outcomes.push_back(DriveOutcomeCode(step.outcome));
    pose();
    if (step.done()) break;
  }
  const py::ssize_t steps = static_cast<py::ssize_t>(rewards.size());
  py::dict out;
  py::array_t<float> o({steps + 1, d});
  std::memcpy(o.mutable_data(), obs.data(), sizeof(float) * d * (steps + 1));
  out["obs"] = o;
  out["rewards"] = py::array_t<double>(steps, rewards.data());
  out["outcomes"] = py::array_t<int>(steps, outcomes.data());
  py::array_t<double> p({steps + 1, py::ssize_t{3}});
  std::memcpy(p.mutable_data(), poses.data(), sizeof(double) * poses.size());
  out["poses"] = p;
  return out;
}

/// The lattice learners' loop (DqnAgent::TrainEpisode's transitions) on given actions.
py::dict LatticeReference(const ScenePtr& scene, const py::dict& params,
                          const std::vector<int>& actions) {
  const auto setup = MakeLattice(scene, params);
  const auto& mdp = *setup->mdp;
  std::vector<int> states{mdp.start_state()}, outcomes;
  std::vector<double> rewards;
  int s = mdp.start_state();
  for (size_t t = 0; t < actions.size() && static_cast<long>(t) < setup->max_steps; ++t) {
    const auto& tr = mdp.Step(s, actions[t]);
    rewards.push_back(tr.reward);
    outcomes.push_back(tr.outcome);
    if (tr.outcome == learners::LatticeMdp::kCollision) break;
    s = tr.next;
    states.push_back(s);
    if (tr.outcome == learners::LatticeMdp::kGoal) break;
  }
  py::dict out;
  out["states"] = states;
  out["rewards"] = rewards;
  out["outcomes"] = outcomes;
  return out;
}

py::array_t<float> Filled(py::ssize_t n, float v) {
  py::array_t<float> a(n);
  std::fill(a.mutable_data(), a.mutable_data() + n, v);
  return a;
}

}  // namespace

void BindEnvs(py::module_& m) {
  py::class_<DriveCore>(m, "DriveCore", "ddpg's continuous environment (learners/env/drive_env.h)")
      .def(py::init<ScenePtr, const py::dict&>(), py::arg("scene"), py::arg("params"))
      .def("reset", &DriveCore::Reset)
      .def("step", &DriveCore::Step, py::arg("action"))
      .def("observe", &DriveCore::Observe)
      .def_property_readonly("observation_size",
                             [](const DriveCore& c) { return c.env().observation_size(); })
      .def_property_readonly("observation_layout",
                             [](const DriveCore& c) { return c.env().ObservationLayout(); })
      .def_property_readonly("max_episode_steps",
                             [](const DriveCore& c) { return c.env().options().max_episode_steps; })
      .def_property_readonly("pose",
                             [](const DriveCore& c) {
                               const auto& p = c.env().pose();
                               return py::make_tuple(p.x, p.y, p.theta);
                             })
      .def_property_readonly("steps", [](const DriveCore& c) { return c.env().steps(); })
      .def_property_readonly("observation_low",
                             [](const DriveCore& c) {
                               auto low = Filled(c.env().observation_size(), 0.0f);
                               for (int k = 1; k < learners::DriveEnvOptions::kObservationHead; ++k)
                                 low.mutable_data()[k] = -1.0f;
                               return low;
                             })
      .def_property_readonly("observation_high", [](const DriveCore& c) {
        auto high = Filled(c.env().observation_size(), 1.0f);
        high.mutable_data()[0] = std::numeric_limits<float>::infinity();  // D / diagonal
        return high;
      });
  py::class_<LatticeCore>(m, "LatticeCore", "the lattice MDP of Table 1 (learners/env)")
      .def(py::init<ScenePtr, const py::dict&>(), py::arg("scene"), py::arg("params"))
      .def("reset", &LatticeCore::Reset)
      .def("step", &LatticeCore::Step, py::arg("action"))
      .def("observe", &LatticeCore::Observe)
      .def_property_readonly("num_actions",
                             [](const LatticeCore& c) { return c.setup().mdp->num_actions(); })
      .def_property_readonly("num_states",
                             [](const LatticeCore& c) { return c.setup().mdp->num_states(); })
      .def_property_readonly("observation_size",
                             [](const LatticeCore& c) { return c.setup().features->size(); })
      .def_property_readonly("feature_names",
                             [](const LatticeCore& c) { return c.setup().features->names(); })
      .def_property_readonly("max_episode_steps",
                             [](const LatticeCore& c) { return c.setup().max_steps; })
      .def_property_readonly("discount",
                             [](const LatticeCore& c) { return c.setup().options.mdp.discount; })
      .def_property_readonly("state", [](const LatticeCore& c) { return c.state().state; })
      .def_property_readonly("pose", [](const LatticeCore& c) {
        const auto p = c.setup().mdp->StatePose(c.state().state);
        return py::make_tuple(p.x, p.y, p.theta);
      });
  m.def("_drive_reference", &DriveReference, py::arg("scene"), py::arg("params"),
        py::arg("actions"));
  m.def("_lattice_reference", &LatticeReference, py::arg("scene"), py::arg("params"),
        py::arg("actions"));
}

}  // namespace planbench::python
