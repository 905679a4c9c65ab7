#include "bench/experiment.h"

#include <limits.h>
#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/closed_loop.h"
#include "bench/experiment_reader.h"
#include "bench/registry.h"
#include "maps/generator.h"
#include "maps/input.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

using experiment_internal::Canonical;
using experiment_internal::Directory;
using experiment_internal::Reader;
using experiment_internal::ReadScene;
using experiment_internal::Relative;
using method::ConfigError;

constexpr const char* kFormat = "planbench-experiment/1";

bool SafeLabel(const std::string& label) {
  return !label.empty() && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
           c == '+';
  });
}

method::Budget ReadBudget(const Reader& r, const YAML::Node& node, method::Budget budget,
                          const std::string& where) {
  r.ExpectMap(node, where, {}, {"time_limit_s", "max_episodes", "memory_limit_mb", "iterations"});
  if (node["time_limit_s"])
    budget.time_limit_s = r.Positive(node["time_limit_s"], where + ".time_limit_s");
  if (node["max_episodes"])
    budget.max_episodes = r.Integer(node["max_episodes"], where + ".max_episodes", 1);
  if (node["iterations"])
    budget.iterations = r.Integer(node["iterations"], where + ".iterations", 1);
  if (node["memory_limit_mb"]) {
    budget.memory_limit_mb = r.Positive(node["memory_limit_mb"], where + ".memory_limit_mb");
    if (budget.memory_limit_mb < 16)
      r.Fail(node["memory_limit_mb"], where + ".memory_limit_mb must be >= 16");
  }
  const std::string bad = budget.Validate();
  if (!bad.empty()) r.Fail(node, where + ": " + bad);
  return budget;
}

std::vector<uint64_t> ReadSeeds(const Reader& r, const YAML::Node& node) {
  std::vector<uint64_t> seeds;
  if (node.IsScalar()) {
    const long long n = r.Integer(node, "seeds", 1);
    if (n > 100000) r.Fail(node, "seeds must be at most 100000, not " + node.Scalar());
    for (long long i = 1; i <= n; ++i) seeds.push_back(static_cast<uint64_t>(i));
    return seeds;
  }
  if (!node.IsSequence() || node.size() == 0) {
    r.Fail(node, "seeds must be a count N (seeds 1..N) or a non-empty list of integers");
  }
  std::set<uint64_t> seen;
  for (const auto& item : node) {
    const auto seed = static_cast<uint64_t>(r.Integer(item, "a seed", 0));
    if (!seen.insert(seed).second) r.Fail(item, "seed " + item.Scalar() + " is listed twice");
    seeds.push_back(seed);
  }
  return seeds;
}

/// A method entry's `closed_loop:` mapping (ClosedLoopOptions::Set names a bad key or value).
ClosedLoopOptions ReadClosedLoop(const Reader& r, const YAML::Node& loop) {
  if (!loop.IsMap()) r.Fail(loop, "closed_loop must be a mapping of option: value");
  ClosedLoopOptions o;
  for (const auto& kv : loop) {
    const std::string key = r.Text(kv.first, "a closed-loop option");
    if (!kv.second.IsScalar()) r.Fail(kv.second, "closed_loop." + key + " must be a value");
    const std::string bad = o.Set(key, kv.second.Scalar());
    if (!bad.empty()) r.Fail(kv.second, bad);
  }
  const std::string bad = o.Validate();
  if (!bad.empty()) r.Fail(loop, "closed_loop: " + bad);
  return o;
}

/// Builds the experiment as files are read: scenes by name, configurations by label, runs by key.
class Builder {
 public:
  explicit Builder(const ExperimentLoadOptions& options) : options_(options) {}

  std::optional<size_t> AddScene(SceneEntry e, const Reader& r, const YAML::Node& node) {
    for (size_t i = 0; i < x_.scenes.size(); ++i) {
      if (x_.scenes[i].scene.name != e.scene.name) continue;
      if (x_.scenes[i].identity != e.identity) {
        r.Fail(node, "scene name '" + e.scene.name + "' already names another scene (" +
                         x_.scenes[i].where + ")");
      }
      return i;
    }
    x_.scenes.push_back(std::move(e));
    return x_.scenes.size() - 1;
  }

  /// Null for a skipped unknown method.
  std::optional<size_t> AddMethod(const Reader& r, const YAML::Node& node,
                                  const method::Budget& file_budget, bool file_gives_time_limit,
                                  long train_set) {
    r.ExpectMap(node, "a method entry", {"method"},
                {"label", "set", "smooth", "budget", "closed_loop"});
    MethodEntry m;
    m.method = r.Text(node["method"], "method");
    m.label = node["label"] ? r.Text(node["label"], "label") : m.method;
    if (!SafeLabel(m.label)) {
      r.Fail(node["label"] ? node["label"] : node,
             "label '" + m.label + "' may hold only letters, digits and - _ . +");
    }
    if (node["set"]) {
      const YAML::Node set = node["set"];
      if (!set.IsMap()) r.Fail(set, "set must be a mapping of parameter: value");
      for (const auto& kv : set) {
        const std::string key = r.Text(kv.first, "a parameter name");
        if (!kv.second.IsScalar())
          r.Fail(kv.second, "parameter " + key + " must be a single value");
        m.settings.push_back(key + "=" + kv.second.Scalar());
      }
    }
    if (node["smooth"]) m.smooth = r.Bool(node["smooth"], "smooth");
    if (const YAML::Node loop = node["closed_loop"]) m.closed_loop = ReadClosedLoop(r, loop);
    m.budget = node["budget"] ? ReadBudget(r, node["budget"], file_budget, "budget") : file_budget;
    // No budget of the entry or of its file gives a time limit: the method's own.
    m.time_limit_default =
        !file_gives_time_limit && !(node["budget"] && node["budget"]["time_limit_s"]);
    if (m.time_limit_default) m.budget.time_limit_s = DefaultTimeLimit(m.method);
    m.where = r.Where(node);

    if (!FindMethod(m.method)) {
      if (options_.allow_missing_methods) {
        if (!missing_labels_.insert(m.label).second) return std::nullopt;
        x_.missing.push_back({m.label, m.method, m.where});
        return std::nullopt;
      }
      std::string error;
      MakeMethod(m.method, {}, &error);  // the registry's message lists the valid names
      unknown_.push_back(m.where + ": " + error);
      if (unknown_line_ == 0) {
        unknown_file_ = r.file();
        unknown_line_ = r.Line(node["method"]);
      }
      return std::nullopt;
    }
    std::string error;
    // The policy parameter is what each training saves: refused before the settings are
    // validated, since validating it would try to load a file that the run has not made yet.
    if (train_set >= 0) {
      if (const auto plain = MakeMethod(m.method, {}, &error);
          plain && plain->capabilities().transfers) {
        const std::string policy = plain->policy_parameter();
        for (const auto& kv : m.settings) {
          if (kv.substr(0, kv.find('=')) == policy) {
            r.Fail(node["set"], "set: " + policy + " is what each training of " + m.label +
                                    " saves (train_scenes): leave it out, or run " + m.label +
                                    " in a file without train_scenes");
          }
        }
      }
    }
    const auto method = MakeMethod(m.method, m.settings, &error);
    if (!method) r.Fail(node["set"] ? node["set"] : node, error);
    m.params = method->params().Values();
    m.capabilities = method->capabilities();
    // A learner's policy parameter says whether it runs with a loaded policy (the report's
    // amortised planning); only a transferring one trains on train_scenes.
    if (m.capabilities.transfers || m.capabilities.learns)
      m.policy_parameter = method->policy_parameter();
    if (m.capabilities.transfers) m.train_set = train_set;

    for (size_t i = 0; i < x_.methods.size(); ++i) {
      const MethodEntry& o = x_.methods[i];
      if (o.label != m.label) continue;
      auto settings = [](std::vector<std::string> s) {
        std::sort(s.begin(), s.end());
        return s;
      };
      const bool same = o.method == m.method && settings(o.settings) == settings(m.settings) &&
                        o.smooth == m.smooth && o.budget.time_limit_s == m.budget.time_limit_s &&
                        o.budget.max_episodes == m.budget.max_episodes &&
                        o.budget.memory_limit_mb == m.budget.memory_limit_mb &&
                        o.budget.iterations == m.budget.iterations && o.train_set == m.train_set &&
                        o.closed_loop.Values() == m.closed_loop.Values();
      if (!same) {
        r.Fail(node, "label '" + m.label + "' already names a different configuration (" + o.where +
                         "): give this one another label");
      }
      return i;
    }
    x_.methods.push_back(std::move(m));
    return x_.methods.size() - 1;
  }

  void AddRun(size_t method, size_t scene, uint64_t seed, long training) {
    if (seen_.insert({method, scene, seed}).second)
      x_.runs.push_back({method, scene, seed, training});
  }

  /// The training of (method, seed), added once.
  long AddTraining(size_t method, uint64_t seed) {
    for (size_t i = 0; i < x_.trainings.size(); ++i) {
      if (x_.trainings[i].method == method && x_.trainings[i].seed == seed)
        return static_cast<long>(i);
    }
    x_.trainings.push_back({method, seed});
    return static_cast<long>(x_.trainings.size()) - 1;
  }

  /// Reads a file's `train_scenes:` as the set NAME-train; the same set reached through two
  /// files is one set.
  long AddTrainSet(const Reader& r, const YAML::Node& node, const std::string& file_name) {
    if (!node.IsSequence() || node.size() == 0)
      r.Fail(node, "train_scenes must be a non-empty list");
    TrainSet set;
    set.name = file_name + "-train";
    set.where = r.Where(node);
    std::set<std::string> names;
    for (const auto& item : node) {
      SceneEntry e = ReadScene(r, item);
      const std::string moving = maps::MovingObstaclesProblem(e.scene);
      if (!moving.empty()) r.Fail(item, moving);
      if (!names.insert(e.scene.name).second)
        r.Fail(item, "train scene '" + e.scene.name + "' is listed twice");
      set.scenes.push_back(std::move(e));
    }
    const auto identity = [](const TrainSet& t) {
      std::string id;
      for (const auto& e : t.scenes) id += e.identity + "\n";
      return id;
    };
    for (size_t i = 0; i < x_.train_sets.size(); ++i) {
      if (x_.train_sets[i].name != set.name) continue;
      if (identity(x_.train_sets[i]) != identity(set)) {
        r.Fail(node, "the train set " + set.name +
                         " (from the file's name) already names other "
                         "train scenes (" +
                         x_.train_sets[i].where + "): rename one file");
      }
      return static_cast<long>(i);
    }
    x_.train_sets.push_back(std::move(set));
    return static_cast<long>(x_.train_sets.size()) - 1;
  }

  /// A file's scenes (or test_scenes, with its train_scenes) and methods: every combination
  /// is a run of each seed.
  void AddScenesAndMethods(const Reader& r, const YAML::Node& root, const std::string& name,
                           const char* scenes_key, const std::vector<uint64_t>& seeds,
                           const method::Budget& budget) {
    const long train_set = root["train_scenes"] ? AddTrainSet(r, root["train_scenes"], name) : -1;
    const YAML::Node scenes = root[scenes_key];
    if (!scenes.IsSequence() || scenes.size() == 0)
      r.Fail(scenes, std::string(scenes_key) + " must be a non-empty list");
    std::vector<size_t> scene_ids;
    std::set<std::string> names;
    for (const auto& item : scenes) {
      SceneEntry e = ReadScene(r, item);  // a name, a file, generate: or file: with a query
      if (!names.insert(e.scene.name).second)
        r.Fail(item, "scene '" + e.scene.name + "' is listed twice");
      if (train_set >= 0) {
        for (const auto& t : x_.train_sets[train_set].scenes) {
          if (t.identity == e.identity) {
            r.Fail(item, "test scene '" + e.scene.name + "' is also a train scene (" + t.where +
                             "): a test scene must be held out");
          }
        }
      }
      scene_ids.push_back(*AddScene(std::move(e), r, item));
    }
    const YAML::Node methods = root["methods"];
    if (!methods.IsSequence() || methods.size() == 0)
      r.Fail(methods, "methods must be a non-empty list");
    std::vector<size_t> method_ids;
    std::set<std::string> labels;
    for (const auto& item : methods) {
      const std::string label = item.IsMap() && item["label"] && item["label"].IsScalar()
                                    ? item["label"].Scalar()
                                    : (item.IsMap() && item["method"] && item["method"].IsScalar()
                                           ? item["method"].Scalar()
                                           : "");
      if (!label.empty() && !labels.insert(label).second) {
        r.Fail(item, "label '" + label +
                         "' is listed twice in this file: give each configuration its own label");
      }
      const bool gives_time_limit = root["budget"] && root["budget"]["time_limit_s"];
      if (const auto id = AddMethod(r, item, budget, gives_time_limit, train_set))
        method_ids.push_back(*id);
    }
    for (size_t m : method_ids) {
      if (x_.methods[m].train_set < 0) continue;
      for (uint64_t seed : seeds) AddTraining(m, seed);
    }
    for (size_t s : scene_ids) {
      for (size_t m : method_ids) {
        const maps::Scene& scene = x_.scenes[s].scene;
        if (!scene.moving.empty() && !DrivesInClosedLoop(x_.methods[m].capabilities)) {
          const auto colon = x_.methods[m].where.rfind(':');
          throw ConfigError(x_.methods[m].where.substr(0, colon),
                            std::stoi(x_.methods[m].where.substr(colon + 1)),
                            ClosedLoopRefusal(x_.methods[m].method, scene.name));
        }
        CheckMethodTakesScene(m, s);
        for (uint64_t seed : seeds)
          AddRun(m, s, seed, x_.methods[m].train_set >= 0 ? AddTraining(m, seed) : -1);
      }
    }
  }

  /// Reads one file (and what it includes); `seeds_override` comes from an including file.
  void ReadFile(const std::string& path, const std::optional<std::vector<uint64_t>>& seeds_override,
                std::vector<std::string>& stack, const Reader* includer,
                const YAML::Node* include_node) {
    const std::string canonical = Canonical(path);
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
      includer->Fail(*include_node, "include cycle: " + path + " includes itself");
    }
    std::string text;
    try {
      text = maps::ReadInputFile(path, "experiment file");
    } catch (const ConfigError& e) {
      if (includer) {
        includer->Fail(*include_node, "cannot open included file " + path + " (" + e.what() + ")");
      }
      throw;
    }
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw ConfigError(path, 0,
                        std::string("empty file (expected a ") + kFormat + " YAML mapping)");
    }
    const YAML::Node root = maps::LoadYamlDocument(text, path);
    const Reader r(path);
    if (!root.IsMap())
      r.Fail(root, std::string("an experiment must be a YAML mapping with format: ") + kFormat);
    r.ExpectMap(
        root, "the experiment", {"format", "name", "seeds"},
        {"description", "budget", "scenes", "methods", "include", "train_scenes", "test_scenes"});
    if (!root["format"].IsScalar() || root["format"].Scalar() != kFormat) {
      r.Fail(root["format"], std::string("format must be ") + kFormat);
    }
    const std::string name = r.Text(root["name"], "name");
    if (root["description"] && !root["description"].IsScalar())
      r.Fail(root["description"], "description must be text");
    const auto own_seeds = ReadSeeds(r, root["seeds"]);
    const auto& seeds = seeds_override ? *seeds_override : own_seeds;
    const method::Budget budget = root["budget"]
                                      ? ReadBudget(r, root["budget"], method::Budget{}, "budget")
                                      : method::Budget{};
    if (stack.empty()) {
      x_.name = name;
      x_.file = path;
    }

    const bool has_include = static_cast<bool>(root["include"]);
    if (root["scenes"] && root["test_scenes"]) {
      r.Fail(root["test_scenes"],
             "give scenes or test_scenes, not both (test_scenes are the scenes of the runs)");
    }
    if (root["train_scenes"] && !root["test_scenes"]) {
      r.Fail(root["train_scenes"],
             "train_scenes needs test_scenes: the scenes that the trained policies then solve");
    }
    const char* scenes_key = root["test_scenes"] ? "test_scenes" : "scenes";
    const bool has_scenes = static_cast<bool>(root[scenes_key]);
    const bool has_methods = static_cast<bool>(root["methods"]);
    if (!has_include && (!has_scenes || !has_methods)) {
      r.Fail(root, std::string("missing key '") + (has_scenes ? "methods" : scenes_key) +
                       "' in the experiment (or give include)");
    }
    if (has_scenes != has_methods) {
      r.Fail(root, std::string("scenes and methods go together: missing key '") +
                       (has_scenes ? "methods" : scenes_key) + "'");
    }

    stack.push_back(canonical);
    if (has_include) {
      const YAML::Node inc = root["include"];
      if (!inc.IsSequence() || inc.size() == 0)
        r.Fail(inc, "include must be a non-empty list of files");
      for (const auto& item : inc) {
        const std::string file = r.Text(item, "an included file");
        ReadFile(Relative(path, file), seeds, stack, &r, &item);
      }
    }
    if (has_scenes) AddScenesAndMethods(r, root, name, scenes_key, seeds, budget);
    stack.pop_back();
  }

  /// A configuration that loads a policy file (not one that a training of this experiment makes)
  /// must fit the scene: Method::CheckProblem, asked once per configuration and scene.
  void CheckMethodTakesScene(size_t m, size_t s) {
    const MethodEntry& entry = x_.methods[m];
    if (entry.train_set >= 0 || entry.policy_parameter.empty()) return;
    const auto policy = entry.params.find(entry.policy_parameter);
    if (policy == entry.params.end() || policy->second.empty()) return;
    if (!checked_.insert({m, s}).second) return;
    std::string error;
    const auto method = MakeMethod(entry.method, entry.settings, &error);
    if (!method) return;  // AddMethod made it with these settings
    auto problem = problems_.find(s);
    if (problem == problems_.end()) {
      const maps::Scene& scene = x_.scenes[s].scene;
      problem = problems_.emplace(s, scene.MakeProblem(scene.BuildWorld())).first;
    }
    const std::string why = method->CheckProblem(problem->second);
    if (why.empty()) return;
    const auto colon = entry.where.rfind(':');
    throw ConfigError(entry.where.substr(0, colon), std::stoi(entry.where.substr(colon + 1)),
                      entry.label + " cannot run on scene '" + x_.scenes[s].scene.name + "' (" +
                          x_.scenes[s].where + "): " + why);
  }

  Experiment Finish() {
    if (!unknown_.empty()) {
      std::string what = unknown_.front().substr(unknown_.front().find(": ") + 2);
      for (size_t i = 1; i < unknown_.size(); ++i) what += "\n" + unknown_[i];
      throw ConfigError(unknown_file_, unknown_line_, what);
    }
    for (const auto& t : x_.train_sets) {
      for (const auto& e : x_.scenes) {
        if (e.scene.name == t.name) {
          const auto colon = t.where.rfind(':');
          throw ConfigError(t.where.substr(0, colon), std::stoi(t.where.substr(colon + 1)),
                            "the train set's name " + t.name + " is also a scene's name (" +
                                e.where + "): rename the scene");
        }
      }
    }
    if (x_.runs.empty()) {
      throw ConfigError(
          x_.file, 0,
          "the experiment has no runs (no configuration whose method is in this build)");
    }
    return std::move(x_);
  }

 private:
  ExperimentLoadOptions options_;
  Experiment x_;
  std::set<std::tuple<size_t, size_t, uint64_t>> seen_;
  std::set<std::pair<size_t, size_t>> checked_;   ///< (method, scene) CheckProblem asked
  std::map<size_t, geometry::Problem> problems_;  ///< by scene, built for CheckProblem
  std::set<std::string> missing_labels_;
  std::vector<std::string> unknown_;
  std::string unknown_file_;
  int unknown_line_ = 0;
};

}  // namespace

Experiment LoadExperiment(const std::string& path, const ExperimentLoadOptions& options) {
  Builder builder(options);
  std::vector<std::string> stack;
  builder.ReadFile(path, std::nullopt, stack, nullptr, nullptr);
  return builder.Finish();
}

std::string PolicyPath(const std::string& out_dir, const MethodEntry& method, uint64_t seed) {
  return out_dir + "/policies/" + method.label + "/seed-" + std::to_string(seed) + "." +
         method.policy_parameter;
}

}  // namespace planbench::bench
