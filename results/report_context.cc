#include "results/report_context.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "results/report_claims.h"

namespace planbench::results::report {

Index::Index(const std::vector<Run>& runs) {
  for (const auto& r : runs) groups_[{r.scene, r.label}].push_back(&r);
}

const Group& Index::Find(const std::string& scene, const std::string& label) const {
  static const Group empty;
  const auto it = groups_.find({scene, label});
  return it == groups_.end() ? empty : it->second;
}

ReportContext::ReportContext(const std::string& dir, const ExperimentInfo& info,
                             const std::vector<Run>& runs, const ReportOptions& options)
    : dir(dir),
      info(info),
      runs(runs),
      options(options),
      index(runs),
      claims_csv(dir + "/claims.csv", ClaimCsvHeader()) {}

std::vector<std::optional<double>> Values(const Group& group, const std::string& key) {
  std::vector<std::optional<double>> out;
  for (const Run* r : group) out.push_back(r->Value(key));
  return out;
}

std::vector<double> Present(const Group& group, const std::string& key) {
  std::vector<double> out;
  for (const Run* r : group) {
    if (const auto v = r->Value(key)) out.push_back(*v);
  }
  return out;
}

int Successes(const Group& group) {
  return static_cast<int>(
      std::count_if(group.begin(), group.end(), [](const Run* r) { return r->solved; }));
}

bool Collided(const Run& r) {
  if (r.path_valid && !*r.path_valid) return true;
  const auto it = r.extra.find("rollout_collided");
  if (it != r.extra.end() && it->second > 0) return true;
  return r.note.find("rollout collides") != std::string::npos;
}

std::vector<double> SolvedValues(const Group& g, const std::string& key) {
  std::vector<double> v;
  for (const Run* r : g) {
    const auto x = r->Value(key);
    if (r->solved && x) v.push_back(*x);
  }
  return v;
}

std::vector<const ConfigInfo*> ConfigsOn(const ExperimentInfo& info, const std::string& scene) {
  std::set<std::string> labels;
  for (const auto& r : info.runs) {
    if (r.scene == scene) labels.insert(r.label);
  }
  std::vector<const ConfigInfo*> out;
  for (const auto& c : info.configs) {
    if (labels.count(c.label)) out.push_back(&c);
  }
  return out;
}

int Planned(const ExperimentInfo& info, const std::string& scene, const std::string& label) {
  return static_cast<int>(std::count_if(info.runs.begin(), info.runs.end(), [&](const RunKey& r) {
    return r.scene == scene && r.label == label;
  }));
}

std::string Settings(const ConfigInfo& c) {
  std::string s = c.method;
  for (const auto& [k, v] : c.settings) s += " " + k + "=" + v;
  if (c.smooth) s += " smooth";
  return s;
}

std::string Absence(const ExperimentInfo& info, const std::string& label) {
  for (const auto& m : info.missing) {
    if (m.label == label) return "method " + m.method + " not in this build (" + m.where + ")";
  }
  return "not in this experiment";
}

namespace {

/// Why no run of a group solved: each status with its count, and the first run's note of it
/// ("5 infeasible: the goal is enclosed"), so that a 0/N row explains itself in the report.
std::string WhyUnsolved(const Group& g) {
  std::map<std::string, std::pair<int, std::string>> by_status;
  std::vector<std::string> order;
  for (const Run* r : g) {
    auto& [count, note] = by_status[r->status];
    if (count++ == 0) {
      order.push_back(r->status);
      note = r->note;
    }
  }
  std::string s;
  for (const auto& status : order) {
    const auto& [count, note] = by_status[status];
    std::string one = std::to_string(count) + " " + status;
    if (!note.empty()) {
      std::string n = note.substr(0, note.find('\n'));
      if (n.size() > 120) n = n.substr(0, 117) + "...";
      one += ": " + n;
    }
    s += (s.empty() ? "" : "; ") + one;
  }
  return s;
}

}  // namespace

std::string SolvedCell(const ExperimentInfo& info, const Group& g, const std::string& scene,
                       const std::string& label) {
  const int planned = Planned(info, scene, label);
  std::string s = std::to_string(Successes(g)) + "/" + std::to_string(g.size());
  if (static_cast<int>(g.size()) < planned) s += " (of " + std::to_string(planned) + " planned)";
  if (!g.empty() && Successes(g) == 0) s += " (" + WhyUnsolved(g) + ")";
  return s;
}

std::string LatticePoint(const geometry::SceneSpec& s) {
  const long i = std::lround((s.goal.x - s.lattice_origin.x) / s.lattice_spacing);
  const long j = std::lround((s.goal.y - s.lattice_origin.y) / s.lattice_spacing);
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

bool ScriptedLowLevel(const ExperimentInfo& info, const std::string& label) {
  const ConfigInfo* c = info.Config(label);
  if (!c) return false;
  const auto it = c->params.find("low_level");
  return it != c->params.end() && it->second == "scripted";
}

bool HasFigure(const ReportOptions& options, const std::string& file) {
  return std::find(options.figures.begin(), options.figures.end(), file) != options.figures.end();
}

std::vector<const Run*> TrainingsOf(const ReportOptions& options, const std::string& label) {
  std::vector<const Run*> out;
  for (const auto& t : options.trainings) {
    if (t.label == label) out.push_back(&t);
  }
  return out;
}

}  // namespace planbench::results::report
