// N environments stepped in C++ in one call with the GIL released (planbench.make_vec): NumPy
// arrays in and out, and Gymnasium 1.x's next-step autoreset (an environment whose episode
// ended on the last step is reset by this one, which ignores its action and returns its first
// observation with reward 0, neither terminated nor truncated).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "bench/python/envs.h"
#include "method/errors.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

/// What one vector step returns: observations, rewards, terminations, truncations, outcomes.
struct VecBuffers {
  py::array_t<float> obs;
  py::array_t<double> rewards;
  py::array_t<bool> terminated, truncated;
  py::array_t<int8_t> outcomes;
  py::array_t<float> final_obs;  ///< same-step autoreset: each ended episode's last observation
  VecBuffers(py::ssize_t n, py::ssize_t d, bool same_step)
      : obs({n, d}),
        rewards(n),
        terminated(n),
        truncated(n),
        outcomes(n),
        final_obs(same_step ? std::vector<py::ssize_t>{n, d} : std::vector<py::ssize_t>{0, d}) {}
  py::tuple Tuple() const {
    return py::make_tuple(obs, rewards, terminated, truncated, outcomes, final_obs);
  }
  /// Same-step autoreset: keeps row i of obs as its final observation.
  void KeepFinal(py::ssize_t i, py::ssize_t d) {
    std::memcpy(final_obs.mutable_data() + i * d, obs.data() + i * d, sizeof(float) * d);
  }
};

int Code(learners::DriveOutcome o) {
  using learners::DriveOutcome;
  return o == DriveOutcome::kGoal        ? kGoal
         : o == DriveOutcome::kCollision ? kCollision
         : o == DriveOutcome::kTimeLimit ? kTimeLimit
                                         : kMoving;
}

void CheckCount(int n) {
  if (n < 1 || n > 65536) throw method::ConfigError("", 0, "num_envs must be in [1, 65536]");
}

class VecDriveCore {
 public:
  VecDriveCore(ScenePtr scene, const py::dict& params, int n, bool same_step)
      : scene_(std::move(scene)), same_step_(same_step) {
    CheckCount(n);
    const auto options = DriveOptions(params);
    for (int i = 0; i < n; ++i) envs_.push_back(MakeDriveEnv(scene_, options));
    pending_.assign(n, 0);
  }
  int num_envs() const { return static_cast<int>(envs_.size()); }
  int observation_size() const { return envs_[0]->observation_size(); }

  py::array_t<float> Reset() {
    py::array_t<float> obs({py::ssize_t{num_envs()}, py::ssize_t{observation_size()}});
    float* o = obs.mutable_data();
    {
      py::gil_scoped_release release;
      for (int i = 0; i < num_envs(); ++i) {
        envs_[i]->Reset();
        envs_[i]->Observe(o + static_cast<size_t>(i) * observation_size());
        pending_[i] = 0;
      }
    }
    return obs;
  }

  py::tuple Step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = num_envs(), d = observation_size();
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 2) {
      throw method::ConfigError(
          "", 0, "drive: actions must be a num_envs x 2 array (" + std::to_string(n) + " x 2)");
    }
    VecBuffers b(n, d, same_step_);
    const double* a = actions.data();
    float* obs = b.obs.mutable_data();
    double* r = b.rewards.mutable_data();
    bool *term = b.terminated.mutable_data(), *trunc = b.truncated.mutable_data();
    int8_t* out = b.outcomes.mutable_data();
    bool finite = true;
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n && finite; ++i) {
        finite = std::isfinite(a[2 * i]) && std::isfinite(a[2 * i + 1]);
      }
      for (py::ssize_t i = 0; i < n && finite; ++i) {
        auto& env = *envs_[i];
        if (pending_[i]) {
          env.Reset();
          pending_[i] = 0;
          r[i] = 0.0;
          term[i] = trunc[i] = false;
          out[i] = kMoving;
        } else {
          const auto step = env.Step(a + 2 * i);
          r[i] = step.reward;
          term[i] = step.terminal();
          out[i] = static_cast<int8_t>(Code(step.outcome));
          trunc[i] = out[i] == kTimeLimit;
          pending_[i] = step.done();
        }
        env.Observe(obs + i * d);
        if (same_step_ && pending_[i]) {
          b.KeepFinal(i, d);
          env.Reset();
          pending_[i] = 0;
          env.Observe(obs + i * d);
        }
      }
    }
    if (!finite) throw method::ConfigError("", 0, "drive: the actions must be finite");
    return b.Tuple();
  }

 private:
  ScenePtr scene_;
  bool same_step_;
  std::vector<std::unique_ptr<learners::DriveEnv>> envs_;
  std::vector<char> pending_;
};

class VecLatticeCore {
 public:
  VecLatticeCore(ScenePtr scene, const py::dict& params, int n, bool same_step)
      : scene_(std::move(scene)), same_step_(same_step), setup_(MakeLattice(scene_, params)) {
    CheckCount(n);
    states_.assign(n, {setup_->mdp->start_state(), 0});
    pending_.assign(n, 0);
  }
  int num_envs() const { return static_cast<int>(states_.size()); }
  int observation_size() const { return setup_->features->size(); }

  py::array_t<float> Reset() {
    py::array_t<float> obs({py::ssize_t{num_envs()}, py::ssize_t{observation_size()}});
    for (int i = 0; i < num_envs(); ++i) {
      states_[i] = {setup_->mdp->start_state(), 0};
      pending_[i] = 0;
      Write(i, obs.mutable_data());
    }
    return obs;
  }

  py::tuple Step(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = num_envs();
    if (actions.ndim() != 1 || actions.shape(0) != n) {
      throw method::ConfigError("", 0, "lattice: actions must be num_envs integers");
    }
    const int64_t* a = actions.data();
    for (py::ssize_t i = 0; i < n; ++i) {
      if (a[i] < 0 || a[i] >= setup_->mdp->num_actions()) {
        throw method::ConfigError("", 0,
                                  "lattice: action " + std::to_string(a[i]) + " not in [0, " +
                                      std::to_string(setup_->mdp->num_actions()) + ")");
      }
    }
    VecBuffers b(n, observation_size(), same_step_);
    float* obs = b.obs.mutable_data();
    double* r = b.rewards.mutable_data();
    bool *term = b.terminated.mutable_data(), *trunc = b.truncated.mutable_data();
    int8_t* out = b.outcomes.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        if (pending_[i]) {
          states_[i] = {setup_->mdp->start_state(), 0};
          pending_[i] = 0;
          r[i] = 0.0;
          out[i] = kMoving;
        } else {
          out[i] = static_cast<int8_t>(states_[i].Step(*setup_, static_cast<int>(a[i]), &r[i]));
          pending_[i] = out[i] != kMoving;
        }
        term[i] = out[i] == kGoal || out[i] == kCollision;
        trunc[i] = out[i] == kTimeLimit;
        Write(static_cast<int>(i), obs);
        if (same_step_ && pending_[i]) {
          b.KeepFinal(i, observation_size());
          states_[i] = {setup_->mdp->start_state(), 0};
          pending_[i] = 0;
          Write(static_cast<int>(i), obs);
        }
      }
    }
    return b.Tuple();
  }
  py::array_t<int> States() const {
    py::array_t<int> s(num_envs());
    for (int i = 0; i < num_envs(); ++i) s.mutable_data()[i] = states_[i].state;
    return s;
  }
  const LatticeSetup& setup() const { return *setup_; }

 private:
  void Write(int i, float* obs) const {
    const auto col = setup_->features->Of(states_[i].state);
    std::memcpy(obs + static_cast<size_t>(i) * observation_size(), col.data(),
                sizeof(float) * col.size());
  }
  ScenePtr scene_;
  bool same_step_;
  std::shared_ptr<const LatticeSetup> setup_;
  std::vector<LatticeState> states_;
  std::vector<char> pending_;
};

}  // namespace

void BindVecEnvs(py::module_& m) {
  py::class_<VecDriveCore>(m, "VecDriveCore", "N drive environments stepped in one call")
      .def(py::init<ScenePtr, const py::dict&, int, bool>(), py::arg("scene"), py::arg("params"),
           py::arg("num_envs"), py::arg("same_step") = false)
      .def("reset", &VecDriveCore::Reset)
      .def("step", &VecDriveCore::Step, py::arg("actions"))
      .def_property_readonly("num_envs", &VecDriveCore::num_envs)
      .def_property_readonly("observation_size", &VecDriveCore::observation_size);
  py::class_<VecLatticeCore>(m, "VecLatticeCore", "N lattice environments stepped in one call")
      .def(py::init<ScenePtr, const py::dict&, int, bool>(), py::arg("scene"), py::arg("params"),
           py::arg("num_envs"), py::arg("same_step") = false)
      .def("reset", &VecLatticeCore::Reset)
      .def("step", &VecLatticeCore::Step, py::arg("actions"))
      .def("states", &VecLatticeCore::States)
      .def_property_readonly("num_envs", &VecLatticeCore::num_envs)
      .def_property_readonly("num_actions",
                             [](const VecLatticeCore& c) { return c.setup().mdp->num_actions(); })
      .def_property_readonly("observation_size", &VecLatticeCore::observation_size);
}

}  // namespace planbench::python
