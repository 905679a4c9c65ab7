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
#include "bench/registry.h"
#include "maps/generator.h"
#include "maps/input.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

using method::ConfigError;

constexpr const char* kFormat = "planbench-experiment/1";

std::string Directory(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string Relative(const std::string& base_file, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : Directory(base_file) + "/" + path;
}

std::string Canonical(const std::string& path) {
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : path;
}

/// Walks one file's YAML tree; every failure names the file and the node's line.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  int Line(const YAML::Node& node) const {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : 0;
  }
  std::string Where(const YAML::Node& node) const {
    return file_ + ":" + std::to_string(std::max(1, Line(node)));
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    throw ConfigError(file_, Line(node), what);
  }

  void ExpectMap(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& required,
                 const std::set<std::string>& optional) const {
    if (!node.IsMap()) Fail(node, where + " must be a mapping");
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(kv.first, where + " has a key that is not a name");
      const std::string key = kv.first.Scalar();
      if (!required.count(key) && !optional.count(key)) {
        std::string valid;
        for (const auto* set : {&required, &optional}) {
          for (const auto& k : *set) valid += (valid.empty() ? "" : ", ") + k;
        }
        Fail(kv.first, "unknown key '" + key + "' in " + where + " (valid: " + valid + ")");
      }
    }
    for (const auto& key : required) {
      if (!node[key]) Fail(node, "missing key '" + key + "' in " + where);
    }
  }

  std::string Text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(node, what + " must be a non-empty string");
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) Fail(node, what + " must be a number");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
      Fail(node, what + " must be a number, not '" + s + "'");
    if (!std::isfinite(v)) Fail(node, what + " must be finite, not " + s);
    return v;
  }

  double Positive(const YAML::Node& node, const std::string& what) const {
    const double v = Number(node, what);
    if (!(v > 0.0)) Fail(node, what + " must be > 0, not " + node.Scalar());
    return v;
  }

  long long Integer(const YAML::Node& node, const std::string& what, long long min,
                    long long max = LLONG_MAX) const {
    if (!node.IsScalar()) Fail(node, what + " must be an integer");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
      Fail(node, what + " must be an integer, not '" + s + "'");
    }
    if (v < min) Fail(node, what + " must be >= " + std::to_string(min) + ", not " + s);
    if (v > max) Fail(node, what + " must be at most " + std::to_string(max) + ", not " + s);
    return v;
  }

  bool Bool(const YAML::Node& node, const std::string& what) const {
    if (node.IsScalar()) {
      const std::string& s = node.Scalar();
      if (s == "true") return true;
      if (s == "false") return false;
    }
    Fail(node, what + " must be true or false");
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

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

geometry::Vec2 ReadPoint(const Reader& r, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 2) r.Fail(node, what + " must be [x, y]");
  return {r.Number(node[0], what + " x"), r.Number(node[1], what + " y")};
}

/// A range `[low, high]`, or one number for both (`mover_speed: 5`), of positive numbers.
void ReadRange(const Reader& r, const YAML::Node& node, const std::string& what, double* low,
               double* high) {
  if (node.IsSequence()) {
    if (node.size() != 2) r.Fail(node, what + " must be a number or [low, high]");
    *low = r.Positive(node[0], what + " low");
    *high = r.Positive(node[1], what + " high");
    if (*low > *high) r.Fail(node, what + ": low must not exceed high");
  } else {
    *low = *high = r.Positive(node, what);
  }
}

/// The generator's movers (maps::RandomSceneOptions): num_movers discs, their speed and radius
/// ranges and DynaBARN's pattern (line: to and fro between two points of the bounds' edge;
/// bounce: a constant velocity reflecting off the bounds).
void ReadGeneratedMovers(const Reader& r, const YAML::Node& g, maps::RandomSceneOptions* o) {
  if (g["num_movers"])
    o->num_movers = static_cast<int>(
        r.Integer(g["num_movers"], "generate.num_movers", 0, maps::kMaxGeneratedMovers));
  if (g["mover_speed"])
    ReadRange(r, g["mover_speed"], "generate.mover_speed", &o->mover_speed_min,
              &o->mover_speed_max);
  if (g["mover_radius"])
    ReadRange(r, g["mover_radius"], "generate.mover_radius", &o->mover_radius_min,
              &o->mover_radius_max);
  if (g["mover_pattern"]) {
    const std::string p = r.Text(g["mover_pattern"], "generate.mover_pattern");
    if (p == "line") {
      o->mover_pattern = maps::MoverPattern::kLine;
    } else if (p == "bounce") {
      o->mover_pattern = maps::MoverPattern::kBounce;
    } else {
      r.Fail(g["mover_pattern"], "generate.mover_pattern must be line or bounce, not '" + p + "'");
    }
  }
}

SceneEntry ReadGenerated(const Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "a generated scene", {"generate"}, {"name"});
  const YAML::Node g = node["generate"];
  r.ExpectMap(g, "generate", {"seed"},
              {"width", "height", "num_boxes", "num_circles", "min_size", "max_size", "start",
               "goal", "goal_tolerance", "lattice_spacing", "max_attempts", "robot", "num_movers",
               "mover_speed", "mover_radius", "mover_pattern"});
  maps::RandomSceneOptions o;
  const auto seed = static_cast<uint64_t>(r.Integer(g["seed"], "generate.seed", 0));
  if (g["width"]) o.width = r.Positive(g["width"], "generate.width");
  if (g["height"]) o.height = r.Positive(g["height"], "generate.height");
  if (g["num_boxes"])
    o.num_boxes = static_cast<int>(
        r.Integer(g["num_boxes"], "generate.num_boxes", 0, maps::kMaxGeneratedObstacles));
  if (g["num_circles"])
    o.num_circles = static_cast<int>(
        r.Integer(g["num_circles"], "generate.num_circles", 0, maps::kMaxGeneratedObstacles));
  if (g["min_size"]) o.min_size = r.Positive(g["min_size"], "generate.min_size");
  if (g["max_size"]) o.max_size = r.Positive(g["max_size"], "generate.max_size");
  if (g["start"]) o.start = ReadPoint(r, g["start"], "generate.start");
  if (g["goal"]) o.goal = ReadPoint(r, g["goal"], "generate.goal");
  if (g["goal_tolerance"])
    o.goal_tolerance = r.Positive(g["goal_tolerance"], "generate.goal_tolerance");
  if (g["lattice_spacing"])
    o.lattice_spacing = r.Positive(g["lattice_spacing"], "generate.lattice_spacing");
  if (g["max_attempts"])
    o.max_attempts = static_cast<int>(
        r.Integer(g["max_attempts"], "generate.max_attempts", 1, maps::kMaxGeneratedAttempts));
  if (g["robot"]) {
    const YAML::Node robot = g["robot"];
    r.ExpectMap(robot, "generate.robot", {}, {"radius", "wheel_base", "max_wheel_speed"});
    if (robot["radius"]) o.robot.radius = r.Positive(robot["radius"], "generate.robot.radius");
    if (robot["wheel_base"])
      o.robot.wheel_base = r.Positive(robot["wheel_base"], "generate.robot.wheel_base");
    if (robot["max_wheel_speed"]) {
      o.robot.max_wheel_speed =
          r.Positive(robot["max_wheel_speed"], "generate.robot.max_wheel_speed");
    }
  }
  ReadGeneratedMovers(r, g, &o);
  const std::string bad = o.Validate();
  if (!bad.empty()) r.Fail(g, "generate: " + bad);
  SceneEntry e;
  try {
    e.scene = maps::GenerateRandomScene(seed, o);
  } catch (const ConfigError& err) {
    r.Fail(g, std::string("generate: ") + err.what());
  }
  if (node["name"]) {
    e.scene.name = r.Text(node["name"], "name");
    e.scene.source = e.scene.name;
  }
  std::ostringstream id;
  id << "generate seed=" << seed << " width=" << o.width << " height=" << o.height
     << " num_boxes=" << o.num_boxes << " num_circles=" << o.num_circles
     << " min_size=" << o.min_size << " max_size=" << o.max_size << " start=" << o.start.x << ","
     << o.start.y << " goal=" << o.goal.x << "," << o.goal.y
     << " goal_tolerance=" << o.goal_tolerance << " lattice_spacing=" << o.lattice_spacing
     << " max_attempts=" << o.max_attempts << " robot=" << o.robot.radius << ","
     << o.robot.wheel_base << "," << o.robot.max_wheel_speed;
  // Only a scene with movers names them, so that every earlier identity (resume, merge) stays.
  if (o.num_movers > 0) {
    id << " num_movers=" << o.num_movers << " mover_speed=" << o.mover_speed_min << ","
       << o.mover_speed_max << " mover_radius=" << o.mover_radius_min << "," << o.mover_radius_max
       << " mover_pattern=" << (o.mover_pattern == maps::MoverPattern::kBounce ? "bounce" : "line");
  }
  e.identity = id.str();
  e.source = e.identity;
  e.where = r.Where(node);
  return e;
}

/// A map file without a query of its own (a ROS map_server YAML), given one by the entry:
/// {file: map.yaml, start: [x, y] or [x, y, theta], goal: [x, y], robot: {radius, wheel_base,
/// max_wheel_speed}, tolerance, spacing, name}, as `plan` takes --start, --goal and --robot-*.
SceneEntry ReadMapWithQuery(const Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "a map scene", {"file", "start", "goal"},
              {"robot", "tolerance", "spacing", "name"});
  const std::string given = r.Text(node["file"], "file");
  const std::string path = Relative(r.file(), given);
  maps::LoadOptions o;
  const YAML::Node start = node["start"];
  if (!start.IsSequence() || (start.size() != 2 && start.size() != 3))
    r.Fail(start, "start must be [x, y] or [x, y, theta]");
  o.start = geometry::Pose2{r.Number(start[0], "start x"), r.Number(start[1], "start y"),
                            start.size() == 3 ? r.Number(start[2], "start theta") : 0.0};
  o.goal = ReadPoint(r, node["goal"], "goal");
  if (const YAML::Node robot = node["robot"]) {
    r.ExpectMap(robot, "robot", {}, {"radius", "wheel_base", "max_wheel_speed"});
    geometry::Robot b;
    if (robot["radius"]) b.radius = r.Positive(robot["radius"], "robot.radius");
    b.wheel_base =
        robot["wheel_base"] ? r.Positive(robot["wheel_base"], "robot.wheel_base") : 2.0 * b.radius;
    if (robot["max_wheel_speed"])
      b.max_wheel_speed = r.Positive(robot["max_wheel_speed"], "robot.max_wheel_speed");
    o.robot = b;
  }
  if (node["tolerance"]) o.goal_tolerance = r.Positive(node["tolerance"], "tolerance");
  if (node["spacing"]) o.lattice_spacing = r.Positive(node["spacing"], "spacing");
  SceneEntry e;
  try {
    e.scene = maps::LoadScene(path, o);
  } catch (const ConfigError& err) {
    r.Fail(node, "scene '" + given + "': " + err.what());
  }
  if (node["name"]) e.scene.name = r.Text(node["name"], "name");
  std::ostringstream id;
  id << Canonical(path) << " start=" << o.start->x << "," << o.start->y << "," << o.start->theta
     << " goal=" << o.goal->x << "," << o.goal->y;
  if (o.robot)
    id << " robot=" << o.robot->radius << "," << o.robot->wheel_base << ","
       << o.robot->max_wheel_speed;
  if (o.goal_tolerance) id << " tolerance=" << *o.goal_tolerance;
  if (o.lattice_spacing) id << " spacing=" << *o.lattice_spacing;
  e.identity = id.str();
  e.source = given;
  e.where = r.Where(node);
  return e;
}

SceneEntry ReadScene(const Reader& r, const YAML::Node& node) {
  if (node.IsMap() && node["file"]) return ReadMapWithQuery(r, node);
  if (node.IsMap()) return ReadGenerated(r, node);
  const std::string given = r.Text(node, "a scene");
  const auto& builtin = maps::BuiltinSceneNames();
  const bool is_builtin = std::find(builtin.begin(), builtin.end(), given) != builtin.end();
  const std::string path = is_builtin ? maps::ResolveScenePath(given) : Relative(r.file(), given);
  SceneEntry e;
  try {
    e.scene = maps::LoadScene(path);
  } catch (const ConfigError& err) {
    r.Fail(node, "scene '" + given + "': " + err.what());
  }
  if (!e.scene.has_query) r.Fail(node, "scene '" + given + "' has no start and goal");
  e.source = is_builtin ? "built-in " + given : given;
  e.identity = is_builtin && path == given ? e.source : Canonical(path);
  e.where = r.Where(node);
  return e;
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
    if (const YAML::Node loop = node["closed_loop"]) {
      if (!loop.IsMap()) r.Fail(loop, "closed_loop must be a mapping of option: value");
      for (const auto& kv : loop) {
        const std::string key = r.Text(kv.first, "a closed-loop option");
        if (!kv.second.IsScalar()) r.Fail(kv.second, "closed_loop." + key + " must be a value");
        const std::string bad = m.closed_loop.Set(key, kv.second.Scalar());
        if (!bad.empty()) r.Fail(kv.second, bad);
      }
      const std::string bad = m.closed_loop.Validate();
      if (!bad.empty()) r.Fail(loop, "closed_loop: " + bad);
    }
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
                        o.budget.iterations == m.budget.iterations && o.train_set == m.train_set;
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
