#include "results/ompl_log.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace planbench::results {
namespace {

// OMPL's PlannerStatus order; the log's "status ENUM" values index this line.
constexpr const char* kStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
    "Approximate solution|Exact solution|Crash|Abort|Infeasible";

int StatusIndex(const std::string& status) {
  static const std::map<std::string, int> index = {
      {"invalid_start", 1}, {"invalid_goal", 2}, {"timeout", 4},   {"approximate", 5},
      {"exact", 6},         {"crash", 7},        {"infeasible", 9}};
  const auto it = index.find(status);
  return it == index.end() ? 0 : it->second;
}

std::string Real(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Real(const std::optional<double>& v) { return v ? Real(*v) : ""; }

std::string Integer(const std::optional<double>& v) {
  return v ? std::to_string(std::llround(*v)) : "";
}

std::string Bool(bool b) { return b ? "1" : "0"; }

/// A run property: its log name and type, and how to read it from a run.
struct Property {
  std::string name;
  std::string type;
  std::function<std::string(const Run&)> value;
};

std::vector<Property> StandardProperties() {
  auto metric = [](const char* key, bool integer) {
    return [key, integer](const Run& r) {
      return integer ? Integer(r.Value(key)) : Real(r.Value(key));
    };
  };
  // OMPL's own columns first: Planner Arena plots the runs columns from the fourth on.
  return {
      {"time", "REAL", metric("planning_time_s", false)},
      {"memory", "REAL", metric("memory_mb", false)},
      {"status", "ENUM", [](const Run& r) { return std::to_string(StatusIndex(r.status)); }},
      {"solved", "BOOLEAN", [](const Run& r) { return Bool(r.solved); }},
      {"approximate solution", "BOOLEAN",
       [](const Run& r) { return Bool(r.status == "approximate"); }},
      {"correct solution", "BOOLEAN",
       [](const Run& r) { return r.path_valid ? Bool(*r.path_valid) : std::string(); }},
      {"solution length", "REAL", metric("path_length", false)},
      {"solution clearance", "REAL", metric("min_clearance", false)},
      {"solution segments", "INTEGER", metric("path_steps", true)},
      {"seed", "INTEGER", [](const Run& r) { return std::to_string(r.seed); }},
      {"solution length lattice", "REAL", metric("path_length_lattice", false)},
      {"total corner", "REAL", metric("total_corner_rad", false)},
      {"path steps", "INTEGER", metric("path_steps", true)},
      {"convergence time", "REAL", metric("convergence_time_s", false)},
      {"convergence episodes", "INTEGER", metric("convergence_episodes", true)},
      {"last improvement time", "REAL", metric("last_improvement_s", false)},
      {"cumulative reward", "REAL", metric("cumulative_reward", false)},
  };
}

/// An extra key as a column name the database script can ALTER TABLE with.
std::string ColumnName(const std::string& key) {
  static const std::set<std::string> reserved = {
      "select", "from",    "where",   "order", "group", "index",        "table",      "values",
      "key",    "primary", "default", "check", "limit", "on",           "in",         "is",
      "not",    "null",    "as",      "by",    "and",   "or",           "references", "foreign",
      "unique", "add",     "column",  "id",    "runid", "experimentid", "plannerid"};
  std::string name;
  for (char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    name += ok ? c : (c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : '_');
  }
  if (name.empty() || (name[0] >= '0' && name[0] <= '9') || reserved.count(name))
    name = "extra_" + name;
  return name;
}

/// The planner's name in Planner Arena: OMPL's "geometric_"/"control_" prefix for planners, and
/// the method beside the label when they differ ("q-learning M1"), so that a reader of the
/// database sees what ran without the experiment file.
std::string PlannerName(const ConfigInfo& c) {
  const std::string prefix = c.family == "learner" ? "" : (c.kinematic ? "control_" : "geometric_");
  return prefix + (c.label == c.method ? c.method : c.method + " " + c.label);
}

/// Settings values on one line (the database script reads one line per common property).
std::string OneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

std::string SafeFileName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() || out[0] == '.' ? "_" + out : out;
}

namespace {

// The configurations with planned runs on a scene, in experiment order, and the limits of the
// log's header: it has room for one time and one memory limit, the largest any run here had, and
// the comment block says when configurations differ (each has its own as common properties).
struct LogPlan {
  std::vector<const ConfigInfo*> configs;
  double time_limit = 0.0, memory_limit = 0.0;
  double min_time_limit = INFINITY, min_memory_limit = INFINITY;
  int runs_per_planner = 0;
};

LogPlan PlanLog(const ExperimentInfo& info, const std::string& scene_name) {
  std::map<std::string, int> planned;
  for (const auto& r : info.runs) {
    if (r.scene == scene_name) ++planned[r.label];
  }
  LogPlan plan;
  for (const auto& c : info.configs) {
    if (!planned.count(c.label)) continue;
    plan.configs.push_back(&c);
    plan.time_limit = std::max(plan.time_limit, c.budget.time_limit_s);
    plan.memory_limit = std::max(plan.memory_limit, c.budget.memory_limit_mb);
    plan.min_time_limit = std::min(plan.min_time_limit, c.budget.time_limit_s);
    plan.min_memory_limit = std::min(plan.min_memory_limit, c.budget.memory_limit_mb);
    plan.runs_per_planner = std::max(plan.runs_per_planner, planned[c.label]);
  }
  return plan;
}

// The experiment's properties, the comment and CPU blocks, and the counts before the planners.
void WriteLogHeader(const ExperimentInfo& info, const std::string& scene_name,
                    const geometry::SceneSpec& scene, const LogPlan& plan, double total_time,
                    const OmplLogOptions& options, std::ostream& out) {
  out << "planbench version " << options.version << "\n";
  out << "Experiment " << info.name << "-" << scene_name << "\n";
  out << "7 experiment properties\n";
  out << "scene STRING = " << OneLine(scene_name) << "\n";
  out << "width REAL = " << Real(scene.bounds.width()) << "\n";
  out << "height REAL = " << Real(scene.bounds.height()) << "\n";
  out << "obstacles INTEGER = " << scene.obstacles.size() << "\n";
  out << "robot_radius REAL = " << Real(scene.robot.radius) << "\n";
  out << "goal_tolerance REAL = " << Real(scene.goal_tolerance) << "\n";
  out << "lattice_spacing REAL = " << Real(scene.lattice_spacing) << "\n";
  out << "Running on " << options.hostname << "\n";
  out << "Starting at " << options.date << "\n";
  out << "<<<|\n";
  out << "planbench experiment " << info.name << " (" << info.file << "), scene " << scene_name
      << " from " << OneLine(scene.source) << "\n";
  out << "start " << Real(scene.start.x) << " " << Real(scene.start.y) << " "
      << Real(scene.start.theta) << ", goal " << Real(scene.goal.x) << " " << Real(scene.goal.y)
      << "\n";
  out << "every run has its own seed: see the run property 'seed'\n";
  if (!plan.configs.empty() &&
      (plan.min_time_limit < plan.time_limit || plan.min_memory_limit < plan.memory_limit)) {
    out << "budgets differ between planners: time limit " << Real(plan.min_time_limit) << " to "
        << Real(plan.time_limit) << " s, memory limit " << Real(plan.min_memory_limit) << " to "
        << Real(plan.memory_limit)
        << " MB; the header gives the largest, each planner its own as the common properties "
           "time_limit_s and memory_limit_mb\n";
  }
  out << "|>>>\n";
  out << "<<<|\n" << (options.cpu_info.empty() ? std::string("unknown\n") : options.cpu_info);
  if (!options.cpu_info.empty() && options.cpu_info.back() != '\n') out << "\n";
  out << "|>>>\n";
  out << "0 is the random seed\n";
  out << Real(plan.time_limit) << " seconds per run\n";
  out << Real(plan.memory_limit) << " MB per run\n";
  out << plan.runs_per_planner << " runs per planner\n";
  out << Real(total_time) << " seconds spent to collect the data\n";
  out << "1 enum type\n" << kStatusEnum << "\n";
  out << plan.configs.size() << " planners\n";
}

// A planner's progress table: the learning curve of a learner, the best cost over time of an
// anytime planner, nothing otherwise. (run, time) is the table's key: one row a time.
void WriteProgress(const std::vector<const Run*>& list, std::ostream& out) {
  const bool learning = std::any_of(list.begin(), list.end(),
                                    [](const Run* r) { return !r->learning_curve.empty(); });
  const bool anytime =
      std::any_of(list.begin(), list.end(), [](const Run* r) { return !r->progress.empty(); });
  if (learning) {
    out << "5 progress properties for each run\n"
        << "time REAL\nepisode INTEGER\nepisode return REAL\nepisode steps INTEGER\n"
        << "reached goal BOOLEAN\n"
        << list.size() << " runs\n";
    for (const Run* r : list) {
      double last = -1.0;
      for (const auto& e : r->learning_curve) {
        if (!(e.time_s > last)) continue;
        last = e.time_s;
        out << Real(e.time_s) << "," << e.episode << "," << Real(e.return_) << "," << e.steps << ","
            << Bool(e.reached_goal) << ",;";
      }
      out << "\n";
    }
  } else if (anytime) {
    out << "2 progress properties for each run\ntime REAL\nbest cost REAL\n"
        << list.size() << " runs\n";
    for (const Run* r : list) {
      double last = -1.0;
      for (const auto& s : r->progress) {
        if (!(s.time_s > last)) continue;
        last = s.time_s;
        out << Real(s.time_s) << "," << Real(s.best_cost) << ",;";
      }
      out << "\n";
    }
  }
}

// One planner: its common properties, its run properties (the standard ones and every extra key
// of its runs), its runs and its progress.
void WritePlanner(const ConfigInfo& c, const std::vector<const Run*>& list, std::ostream& out) {
  out << PlannerName(c) << "\n";
  std::vector<std::pair<std::string, std::string>> common = {
      {"method", c.method},
      {"label", c.label},
      {"family", c.family},
      {"smooth", c.smooth ? "1" : "0"},
      {"time_limit_s", Real(c.budget.time_limit_s)},
      {"max_episodes", std::to_string(c.budget.max_episodes)},
      {"memory_limit_mb", Real(c.budget.memory_limit_mb)}};
  for (const auto& [k, v] : c.params) common.push_back({"param." + k, v});
  out << common.size() << " common properties\n";
  for (const auto& [k, v] : common) out << OneLine(k) << " = " << OneLine(v) << "\n";

  auto properties = StandardProperties();
  std::set<std::string> names;
  for (const auto& p : properties) names.insert(p.name);
  std::set<std::string> extra_keys;
  for (const Run* r : list) {
    for (const auto& [k, v] : r->extra) extra_keys.insert(k);
  }
  for (const auto& key : extra_keys) {
    const std::string name = ColumnName(key);
    if (!names.insert(name).second) continue;
    properties.push_back({name, "REAL", [key](const Run& r) {
                            const auto it = r.extra.find(key);
                            return it == r.extra.end() ? std::string() : Real(it->second);
                          }});
  }
  out << properties.size() << " properties for each run\n";
  for (const auto& p : properties) out << p.name << " " << p.type << "\n";
  out << list.size() << " runs\n";
  for (const Run* r : list) {
    for (const auto& p : properties) out << p.value(*r) << "; ";
    out << "\n";
  }
  WriteProgress(list, out);
  out << ".\n";
}

}  // namespace

std::string OmplLog(const ExperimentInfo& info, const std::string& scene_name,
                    const std::vector<Run>& runs, const OmplLogOptions& options) {
  const geometry::SceneSpec* scene = info.Scene(scene_name);
  if (!scene) throw std::runtime_error("no scene '" + scene_name + "' in the experiment");
  const LogPlan plan = PlanLog(info, scene_name);
  // Each configuration's runs here, in seed order.
  std::map<std::string, std::vector<const Run*>> by_label;
  double total_time = 0.0;
  for (const auto& r : runs) {
    if (r.scene != scene_name) continue;
    by_label[r.label].push_back(&r);
    if (const auto t = r.Value("planning_time_s")) total_time += *t;
  }
  for (auto& [label, list] : by_label) {
    std::sort(list.begin(), list.end(),
              [](const Run* a, const Run* b) { return a->seed < b->seed; });
  }
  std::ostringstream out;
  WriteLogHeader(info, scene_name, *scene, plan, total_time, options, out);
  for (const ConfigInfo* c : plan.configs) WritePlanner(*c, by_label[c->label], out);
  return out.str();
}

std::vector<std::string> WriteOmplLogs(const std::string& dir, const ExperimentInfo& info,
                                       const std::vector<Run>& runs,
                                       const OmplLogOptions& options) {
  const std::string ompl_dir = dir + "/ompl";
  if (::mkdir(ompl_dir.c_str(), 0777) != 0 && errno != EEXIST) {
    throw std::runtime_error("cannot create " + ompl_dir);
  }
  std::vector<std::string> files;
  for (const auto& scene : info.scenes) {
    const std::string path = ompl_dir + "/" + SafeFileName(scene.name) + ".log";
    std::ofstream out(path);
    out << OmplLog(info, scene.name, runs, options);
    if (!out) throw std::runtime_error("cannot write " + path);
    files.push_back(path);
  }
  return files;
}

}  // namespace planbench::results
