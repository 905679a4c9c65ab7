// The experiment as the report, the OMPL logs and `verify` read it (results::ExperimentInfo):
// apart from experiment.cc, which reads and checks the file.
#include <utility>

#include "bench/experiment.h"

namespace planbench::bench {

std::string MethodFamily(const method::Capabilities& capabilities) {
  if (capabilities.test_double) return "test";
  if (capabilities.learns) return "learner";
  if (capabilities.grid_search) return "grid";
  // dwa: a local planner that chooses every control from what it senses, neither a search of
  // the lattice nor a sampling-based planner.
  if (capabilities.acts_step_by_step) return "reactive";
  return "sampling";
}

results::ExperimentInfo MakeExperimentInfo(const Experiment& x) {
  results::ExperimentInfo info;
  info.name = x.name;
  info.file = x.file;
  for (const auto& e : x.scenes) {
    geometry::SceneSpec spec = e.scene;  // the report names a scene as the experiment did
    spec.source = e.source;
    info.scenes.push_back(std::move(spec));
  }
  for (const auto& m : x.methods) {
    results::ConfigInfo c;
    c.label = m.label;
    c.method = m.method;
    c.family = MethodFamily(m.capabilities);
    c.anytime = m.capabilities.anytime;
    c.kinematic = m.capabilities.kinematic;
    for (const auto& kv : m.settings) {
      const auto eq = kv.find('=');
      c.settings[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    c.params = m.params;
    c.smooth = m.smooth;
    c.budget = m.budget;
    c.transfers = m.capabilities.transfers;
    c.policy_parameter = m.policy_parameter;
    if (m.train_set >= 0) c.train_set = x.train_sets[m.train_set].name;
    info.configs.push_back(std::move(c));
  }
  for (const auto& t : x.train_sets) {
    results::TrainSetInfo ti;
    ti.name = t.name;
    for (const auto& e : t.scenes) {
      ti.scenes.push_back(e.scene.name);
      ti.sources.push_back(e.source);
    }
    info.train_sets.push_back(std::move(ti));
  }
  for (const auto& t : x.trainings) {
    const MethodEntry& m = x.methods[t.method];
    info.trainings.push_back({m.label, x.train_sets[m.train_set].name, t.seed});
  }
  info.missing = x.missing;
  for (const auto& r : x.runs) {
    info.runs.push_back({x.methods[r.method].label, x.scenes[r.scene].scene.name, r.seed});
  }
  return info;
}

}  // namespace planbench::bench
