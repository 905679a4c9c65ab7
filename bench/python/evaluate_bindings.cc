// planbench.evaluate: a Python policy's runs on scenes and seeds, recorded through
// bench::SolveAndRecord into DIR/records.jsonl, with DIR/experiment.json extended by its label,
// scenes and runs, so that `planbench report`, `verify`, `merge` and `compare` read the
// directory as they read the output of `planbench run`.
#include <pybind11/stl.h>
#include <sys/stat.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "bench/python/bindings.h"
#include "bench/python/lattice_policy_method.h"
#include "bench/python/policy_method.h"
#include "bench/record_file.h"
#include "bench/registry.h"
#include "bench/report.h"
#include "bench/solve.h"
#include "method/errors.h"
#include "results/experiment_info.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

/// The directory's experiment so far (or a new one named after the label) with `label`'s
/// configuration, the scenes and the planned runs added.
results::ExperimentInfo Extend(const std::string& dir, const std::string& label,
                               const method::Method& m, const method::Budget& budget,
                               const std::map<std::string, std::string>& settings,
                               const std::vector<ScenePtr>& scenes,
                               const std::vector<uint64_t>& seeds) {
  results::ExperimentInfo info;
  if (Exists(dir + "/experiment.json")) {
    info = bench::ReadExperimentInfo(dir);
  } else {
    info.name = label;
    info.file = "planbench.evaluate";
  }
  if (const auto* c = info.Config(label)) {
    if (c->method != m.name()) {
      throw method::ConfigError(
          dir + "/experiment.json", 0,
          "label '" + label + "' is method " + c->method + "'s there: choose another label");
    }
    // One label, one environment: a drive policy's runs and a lattice policy's are different
    // configurations (verify and report would mix them).
    const auto was = c->params.find("env");
    const std::string env_was = was == c->params.end() ? "drive" : was->second;
    const std::string env = m.params().Values().at("env");
    if (env_was != env) {
      throw method::ConfigError(dir + "/experiment.json", 0,
                                "label '" + label + "' is an env=" + env_was +
                                    " policy's there, not env=" + env + ": choose another label");
    }
  } else {
    results::ConfigInfo config;
    config.label = label;
    config.method = m.name();
    config.family = "learner";
    config.kinematic = m.capabilities().kinematic;
    config.settings = settings;
    config.params = m.params().Values();
    config.budget = budget;
    info.configs.push_back(config);
  }
  for (const auto& s : scenes) {
    if (info.Scene(s->scene.name) == nullptr) info.scenes.push_back(s->scene);
  }
  std::set<std::tuple<std::string, std::string, uint64_t>> planned;
  for (const auto& r : info.runs) planned.insert({r.label, r.scene, r.seed});
  for (const auto& s : scenes) {
    for (const uint64_t seed : seeds) {
      if (planned.insert({label, s->scene.name, seed}).second) {
        info.runs.push_back({label, s->scene.name, seed});
      }
    }
  }
  return info;
}

/// Refuses a run that records.jsonl already holds (verify would find it recorded twice).
void RefuseRecorded(const std::string& records, const std::string& label,
                    const std::vector<ScenePtr>& scenes, const std::vector<uint64_t>& seeds) {
  if (!Exists(records)) return;
  std::string warning;
  std::set<bench::RecordKey> have;
  for (const auto& r : bench::ReadRecordFile(records, false, &warning))
    have.insert(bench::KeyOf(r));
  for (const auto& s : scenes) {
    for (const uint64_t seed : seeds) {
      if (have.count({label, s->scene.name, seed})) {
        throw method::ConfigError(records, 0,
                                  "already holds " + label + " on " + s->scene.name + " seed " +
                                      std::to_string(seed) +
                                      ": give another label or another directory");
      }
    }
  }
}

std::vector<std::string> Evaluate(const py::object& policy, const std::vector<ScenePtr>& scenes,
                                  const std::vector<uint64_t>& seeds, const std::string& out,
                                  const std::string& label, const py::object& train,
                                  const std::string& env, const py::dict& params,
                                  std::optional<double> time_limit_s,
                                  std::optional<long> max_episodes, bool report) {
  if (label.empty()) throw method::ConfigError("evaluate", 0, "label must not be empty");
  if (bench::FindMethod(label) != nullptr) {
    throw method::ConfigError("evaluate", 0,
                              "label '" + label + "' is a built-in method's name: choose another");
  }
  if (scenes.empty() || seeds.empty()) {
    throw method::ConfigError("evaluate", 0, "give at least one scene and one seed");
  }
  if (env != "drive" && env != "lattice") {
    throw method::ConfigError("evaluate", 0,
                              "env expects one of: drive, lattice (got '" + env + "')");
  }
  const auto settings = SettingsText(params);
  auto make = [&]() -> std::unique_ptr<method::Method> {
    if (env == "lattice") {
      // The lattice's settings are read as make("lattice") reads them (preset and condition
      // first), when the method is made.
      auto m = std::make_unique<LatticePolicyMethod>(policy, train, params);
      const std::string invalid = m->Validate();
      if (!invalid.empty()) throw method::ConfigError("", 0, "evaluate: " + invalid);
      return m;
    }
    auto m = std::make_unique<PolicyMethod>(policy, train);
    for (const auto& [k, v] : settings) {
      const std::string bad = m->params().Set(k, v);
      if (!bad.empty()) throw method::ConfigError("", 0, "evaluate: " + bad);
    }
    const std::string invalid = m->Validate();
    if (!invalid.empty()) throw method::ConfigError("", 0, "evaluate: " + invalid);
    return m;
  };
  method::Budget budget;
  const bool time_limit_default = !time_limit_s.has_value();
  if (time_limit_s) budget.time_limit_s = *time_limit_s;
  if (max_episodes) budget.max_episodes = *max_episodes;
  const std::string bad = budget.Validate();
  if (!bad.empty()) throw method::ConfigError("evaluate", 0, "budget: " + bad);
  for (const auto& s : scenes) {
    if (!s->scene.has_query) {
      throw method::ConfigError(s->scene.source, 0, "this map has no start and goal");
    }
  }
  bench::MakeDirectory(out);
  const std::string records = out + "/records.jsonl";
  RefuseRecorded(records, label, scenes, seeds);
  auto info = Extend(out, label, *make(), budget, settings, scenes, seeds);
  bench::WriteFile(out + "/experiment.json", results::ToJson(info).dump(1) + "\n");
  std::vector<std::string> texts;
  for (const auto& s : scenes) {
    for (const uint64_t seed : seeds) {
      auto m = make();
      const bench::RunSpec spec{
          m->name(),          label, s->scene.name, seed, budget, m->params().Values(),
          time_limit_default, {}};
      const std::string text = bench::SolveAndRecord(*m, s->problem, spec, false).dump();
      std::ofstream file(records, std::ios::app);
      file << text << "\n";
      if (!file) throw method::SystemError(records + ": cannot append the record");
      texts.push_back(text);
    }
  }
  if (report) bench::GenerateReport(out, info, -1.0);
  return texts;
}

}  // namespace

void BindEvaluate(py::module_& m) {
  BindTrainingLog(m);
  BindLatticeTrainingLog(m);
  m.def("_evaluate", &Evaluate, py::arg("policy"), py::arg("scenes"), py::arg("seeds"),
        py::arg("out"), py::arg("label"), py::arg("train"), py::arg("env"), py::arg("params"),
        py::arg("time_limit_s"), py::arg("max_episodes"), py::arg("report"));
  m.def(
      "_report",
      [](const std::string& dir) {
        const auto s = bench::GenerateReport(dir, bench::ReadExperimentInfo(dir), -1.0);
        return s.records;
      },
      py::arg("dir"));
}

}  // namespace planbench::python
