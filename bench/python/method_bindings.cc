// The method registry and one run from Python: planbench.methods() and planbench.plan(), the
// same path as `planbench plan` (MakeMethod, the budget's checks, SolveAndRecord).
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "bench/python/bindings.h"
#include "bench/record.h"
#include "bench/registry.h"
#include "bench/solve.h"
#include "method/errors.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

/// The method `name` with `params` set and validated; the CLI's message when refused.
std::unique_ptr<method::Method> Make(const std::string& name, const py::dict& params) {
  std::vector<std::string> settings;
  for (const auto& [k, v] : SettingsText(params)) settings.push_back(k + "=" + v);
  std::string error;
  auto m = bench::MakeMethod(name, settings, &error);
  if (!m) throw method::ConfigError("", 0, error);
  return m;
}

/// One run, as `planbench plan SCENE --method M`: the record as JSON text.
std::string Plan(const ScenePtr& scene, const std::string& name, uint64_t seed,
                 std::optional<double> time_limit_s, const py::dict& params,
                 std::optional<long> max_episodes, std::optional<long> iterations, bool smooth,
                 const std::string& label) {
  if (!scene->scene.has_query) {
    throw method::ConfigError(scene->scene.source, 0,
                              "this map has no start and goal: give start= and goal=");
  }
  auto method = Make(name, params);
  method::Budget budget;
  const bool time_limit_default = !time_limit_s.has_value();
  if (time_limit_s && !(*time_limit_s > 0.0)) {
    throw method::ConfigError("time_limit_s", 0, "must be > 0");
  }
  budget.time_limit_s = time_limit_default ? bench::DefaultTimeLimit(name) : *time_limit_s;
  if (max_episodes) {
    if (*max_episodes < 1) throw method::ConfigError("max_episodes", 0, "must be >= 1");
    budget.max_episodes = *max_episodes;
  }
  if (iterations) {
    if (*iterations < 1) throw method::ConfigError("iterations", 0, "must be >= 1");
    budget.iterations = *iterations;
  }
  const std::string bad = budget.Validate();
  if (!bad.empty()) throw method::ConfigError("budget", 0, bad);
  const bench::RunSpec spec{
      name, label, scene->scene.name, seed, budget, method->params().Values(), time_limit_default,
      {}};
  nlohmann::json record;
  {
    py::gil_scoped_release release;
    record = bench::SolveAndRecord(*method, scene->problem, spec, smooth);
  }
  return record.dump();
}

}  // namespace

void BindMethods(py::module_& m) {
  m.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (const auto& info : bench::AllMethods()) names.push_back(info.name);
        return names;
      },
      "every registered method's name, as `planbench list` gives them");
  m.def(
      "method_info",
      [](const std::string& name) {
        const auto* info = bench::FindMethod(name);
        if (info == nullptr) Make(name, py::dict());  // the registry's message, with its guess
        auto method = info->make();
        const auto caps = method->capabilities();
        py::dict d;
        d["name"] = info->name;
        d["summary"] = info->summary;
        d["default_time_limit_s"] = bench::DefaultTimeLimit(name);
        d["params"] = method->params().Values();
        d["learns"] = caps.learns;
        d["anytime"] = caps.anytime;
        d["kinematic"] = caps.kinematic;
        return d;
      },
      py::arg("name"), "a method's summary, default time limit, parameters and capabilities");
  m.def("_plan", &Plan, py::arg("scene"), py::arg("method"), py::arg("seed"),
        py::arg("time_limit_s"), py::arg("params"), py::arg("max_episodes"), py::arg("iterations"),
        py::arg("smooth"), py::arg("label"));
}

}  // namespace planbench::python
