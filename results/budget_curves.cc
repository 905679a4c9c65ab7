#include "results/budget_curves.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "results/stats.h"

namespace planbench::results {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * fraction);
  return buf;
}

std::string Seconds(double s) {
  char buf[32];
  if (s < 1.0) {
    std::snprintf(buf, sizeof buf, "%.3g ms", s * 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  }
  return buf;
}

/// A CSV field: quoted when it holds a comma, a quote or a newline.
std::string Field(const std::string& f) {
  if (f.find_first_of(",\"\n") == std::string::npos) return f;
  std::string q = "\"";
  for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::optional<double> FinalLength(const Run& run) {
  const bool learner = !run.learning_curve.empty();
  const bool holds = learner ? run.path_valid.value_or(false) && run.reaches_goal : run.solved;
  if (!holds) return std::nullopt;
  return run.Value("path_length");
}

/// A point of a curve over `runs`: how many hold a path (`length_at`: the run's best length
/// there, or none) and the median length, a run without a path counting as infinitely long.
template <typename LengthAt>
BudgetPoint PointOf(const std::vector<const Run*>& runs, LengthAt length_at) {
  BudgetPoint p;
  p.runs = static_cast<int>(runs.size());
  std::vector<double> lengths;
  for (const Run* r : runs) {
    const std::optional<double> l = length_at(*r);
    lengths.push_back(l ? *l : kInf);
    p.with_path += l.has_value();
  }
  p.success_rate = p.runs ? static_cast<double>(p.with_path) / p.runs : 0.0;
  const double m = Median(lengths);
  p.median_length = std::isfinite(m) && 2 * p.with_path > p.runs ? m : kNaN;
  return p;
}

}  // namespace

std::optional<double> BestLengthAt(const Run& run, double t) {
  const auto planning = run.Value("planning_time_s");
  if (planning && t >= *planning) return FinalLength(run);
  std::optional<double> best;
  if (!run.learning_curve.empty()) {
    for (const auto& e : run.learning_curve) {
      if (e.time_s > t) break;
      best = e.greedy_length;
    }
    return best;
  }
  for (const auto& s : run.progress) {
    if (s.time_s > t) break;
    if (std::isfinite(s.best_cost)) best = best ? std::min(*best, s.best_cost) : s.best_cost;
  }
  return best;
}

std::optional<double> BestLengthAtWork(const Run& run, double checks) {
  if (!run.collision_checks) return std::nullopt;
  if (checks >= *run.collision_checks) return FinalLength(run);
  std::optional<double> best;
  if (!run.learning_curve.empty()) {
    for (const auto& e : run.learning_curve) {
      if (!e.checks || *e.checks > checks) break;
      best = e.greedy_length;
    }
    return best;
  }
  for (const auto& s : run.progress) {
    if (!s.checks || *s.checks > checks) break;
    if (std::isfinite(s.best_cost)) best = best ? std::min(*best, s.best_cost) : s.best_cost;
  }
  return best;
}

std::vector<double> BudgetTimes(double budget_s, const BudgetCurveOptions& options) {
  std::vector<double> times;
  if (!(budget_s > 0)) return times;
  const double start = std::min(options.start_s, budget_s);
  const double step = 1.0 / std::max(1, options.points_per_decade);
  for (int k = 0;; ++k) {
    const double t = start * std::pow(10.0, k * step);
    if (t >= budget_s * (1 - 1e-9)) break;
    times.push_back(t);
  }
  times.push_back(budget_s);
  return times;
}

std::vector<BudgetCurve> BudgetCurves(const ExperimentInfo& info, const std::vector<Run>& runs,
                                      const BudgetCurveOptions& options) {
  double budget = 0.0;
  for (const auto& c : info.configs) budget = std::max(budget, c.budget.time_limit_s);
  const std::vector<double> times = BudgetTimes(budget, options);
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> groups;
  for (const auto& r : runs) groups[{r.scene, r.label}].push_back(&r);
  std::vector<BudgetCurve> curves;
  for (const auto& scene : info.scenes) {
    // A closed-loop drive among movers (its planning_time_s the whole drive's wall time) is not
    // a query planned within a budget: the Moving obstacles section reports it.
    if (!scene.moving.empty()) continue;
    for (const auto& c : info.configs) {
      const auto it = groups.find({scene.name, c.label});
      if (it == groups.end() || c.family == "test") continue;
      BudgetCurve curve{scene.name, c.label, c.method, c.family, {}};
      // A configuration's curve ends at its own time limit: drawn beyond it, a flat line would
      // claim a path it was never given the time to improve.
      std::vector<double> own;
      for (const double t : times)
        if (t < c.budget.time_limit_s * (1 - 1e-9)) own.push_back(t);
      own.push_back(c.budget.time_limit_s);
      for (const double t : own) {
        BudgetPoint p = PointOf(it->second, [t](const Run& r) { return BestLengthAt(r, t); });
        p.time_s = t;
        curve.points.push_back(p);
      }
      curves.push_back(std::move(curve));
    }
  }
  return curves;
}

std::vector<BudgetCurve> WorkCurves(const ExperimentInfo& info, const std::vector<Run>& runs,
                                    const BudgetCurveOptions& options) {
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> groups;
  double most = 0.0;
  for (const auto& r : runs) {
    groups[{r.scene, r.label}].push_back(&r);
    if (r.collision_checks) most = std::max(most, *r.collision_checks);
  }
  // The grid of checks: 10 a decade from 10 (what one motion check and its ends cost is 1).
  BudgetCurveOptions grid = options;
  grid.start_s = 10.0;
  // Checks come whole: each grid point rounded up, the repeats of the first decade dropped.
  std::vector<double> counts;
  for (const double n : BudgetTimes(std::max(most, 10.0), grid)) {
    const double whole = std::ceil(n - 1e-9);
    if (counts.empty() || whole > counts.back()) counts.push_back(whole);
  }
  std::vector<BudgetCurve> curves;
  for (const auto& scene : info.scenes) {
    // A closed-loop drive among movers (its planning_time_s the whole drive's wall time) is not
    // a query planned within a budget: the Moving obstacles section reports it.
    if (!scene.moving.empty()) continue;
    for (const auto& c : info.configs) {
      const auto it = groups.find({scene.name, c.label});
      if (it == groups.end() || c.family == "test") continue;
      double own_most = 0.0;
      bool counted = true;
      for (const Run* r : it->second) {
        counted &= r->collision_checks.has_value();
        if (r->collision_checks) own_most = std::max(own_most, *r->collision_checks);
      }
      if (!counted) continue;
      BudgetCurve curve{scene.name, c.label, c.method, c.family, {}, true};
      std::vector<double> own;
      for (const double n : counts)
        if (n < own_most * (1 - 1e-9)) own.push_back(n);
      own.push_back(std::max(own_most, 1.0));
      for (const double n : own) {
        BudgetPoint p = PointOf(it->second, [n](const Run& r) { return BestLengthAtWork(r, n); });
        p.checks = n;
        curve.points.push_back(p);
      }
      curves.push_back(std::move(curve));
    }
  }
  return curves;
}

std::vector<FamilyReadOff> ReadOffFamilies(const std::vector<BudgetCurve>& curves,
                                           const BudgetCurveOptions& options) {
  std::vector<std::string> scenes, families;
  for (const auto& c : curves) {
    if (std::find(scenes.begin(), scenes.end(), c.scene) == scenes.end()) scenes.push_back(c.scene);
    if (std::find(families.begin(), families.end(), c.family) == families.end())
      families.push_back(c.family);
  }
  std::vector<FamilyReadOff> out;
  for (const auto& scene : scenes) {
    double best = kInf;
    for (const auto& c : curves) {
      if (c.scene == scene && !c.points.empty() && std::isfinite(c.points.back().median_length))
        best = std::min(best, c.points.back().median_length);
    }
    for (const auto& family : families) {
      FamilyReadOff f;
      f.scene = scene;
      f.family = family;
      f.best_length = std::isfinite(best) ? best : kNaN;
      f.median_length = kNaN;
      f.median_at_budget = kNaN;
      bool any = false;
      for (const auto& c : curves) {
        if (c.scene != scene || c.family != family || c.points.empty()) continue;
        any = true;
        f.success_at_budget = std::max(f.success_at_budget, c.points.back().success_rate);
        if (std::isfinite(c.points.back().median_length))
          f.median_at_budget = std::isfinite(f.median_at_budget)
                                   ? std::min(f.median_at_budget, c.points.back().median_length)
                                   : c.points.back().median_length;
        for (const auto& p : c.points) {
          const bool reaches = p.success_rate >= options.success_target - 1e-12 &&
                               std::isfinite(p.median_length) && std::isfinite(best) &&
                               p.median_length <= best * (1 + options.length_tolerance) + 1e-9;
          if (!reaches) continue;
          const double at = c.work ? p.checks : p.time_s;
          if (!f.earliest_s || at < *f.earliest_s) {
            f.earliest_s = at;
            f.label = c.label;
            f.median_length = p.median_length;
          }
          break;
        }
      }
      if (any) out.push_back(f);
    }
  }
  return out;
}

std::string WriteBudgetSection(const std::string& dir, const ExperimentInfo& info,
                               const std::vector<Run>& runs,
                               const std::vector<std::string>& figures,
                               const BudgetCurveOptions& options) {
  const auto curves = BudgetCurves(info, runs, options);
  const auto readoff = ReadOffFamilies(curves, options);
  {
    std::ofstream csv(dir + "/budget_curves.csv");
    csv << "scene,label,method,family,time_s,runs,with_path,success_rate,median_length\n";
    for (const auto& c : curves) {
      for (const auto& p : c.points) {
        csv << Field(c.scene) << "," << Field(c.label) << "," << c.method << "," << c.family << ","
            << Num(p.time_s) << "," << p.runs << "," << p.with_path << "," << Num(p.success_rate)
            << "," << Num(p.median_length) << "\n";
      }
    }
    if (!csv) throw std::runtime_error("cannot write " + dir + "/budget_curves.csv");
  }
  {
    std::ofstream csv(dir + "/budget_readoff.csv");
    csv << "scene,family,label,earliest_s,median_length,best_length,success_at_budget,"
           "median_at_budget\n";
    for (const auto& f : readoff) {
      csv << Field(f.scene) << "," << f.family << "," << Field(f.label) << ","
          << (f.earliest_s ? Num(*f.earliest_s) : "") << "," << Num(f.median_length) << ","
          << Num(f.best_length) << "," << Num(f.success_at_budget) << "," << Num(f.median_at_budget)
          << "\n";
    }
    if (!csv) throw std::runtime_error("cannot write " + dir + "/budget_readoff.csv");
  }
  std::ostringstream md;
  // An experiment of closed-loop drives only has no budget curves to show (see BuildCurves).
  if (std::all_of(info.scenes.begin(), info.scenes.end(),
                  [](const geometry::SceneSpec& s) { return !s.moving.empty(); }))
    return "";
  md << "## Equal budgets: which gives a better path for the same time?\n\n";
  if (curves.empty()) {
    md << "No configuration has runs yet.\n\n";
    return md.str();
  }
  md << "Every configuration on one time axis (`budget_curves.csv`, `figures/budget_SCENE.png`): "
        "at each time from "
     << Seconds(options.start_s)
     << " to the largest time limit, the share of runs holding a path to the goal and the "
        "median best path length (a run without a path counts as infinitely long, so the median "
        "exists once more than half have one). Anytime planners from their progress samples, "
        "one-shot planners from their planning time on, learners from their learning curve (the "
        "greedy rollout's path after each episode, measured from the start's lattice point). "
        "The table reads off, per family, the earliest grid time at which one of its "
        "configurations has at least "
     << Num(100 * options.success_target) << "% success and a median within "
     << Num(100 * options.length_tolerance)
     << "% of the scene's best (the shortest median any configuration holds at its budget); "
        "the grid has "
     << options.points_per_decade << " times a decade, so a time is an upper bound within "
     << Percent(std::pow(10.0, 1.0 / std::max(1, options.points_per_decade)) - 1)
     << ". Each configuration's curve ends at its own time limit.\n\n";
  for (const auto& scene : info.scenes) {
    bool any = false;
    for (const auto& f : readoff) any |= f.scene == scene.name;
    if (!any) continue;
    md << "### " << scene.name << "\n\n";
    double best = kNaN;
    for (const auto& f : readoff)
      if (f.scene == scene.name) best = f.best_length;
    md << "Best median path length: " << (std::isfinite(best) ? Num(best) : "none") << ".\n\n";
    md << "| family | earliest time to " << Num(100 * options.success_target) << "% success within "
       << Num(100 * options.length_tolerance)
       << "% of the best | by | its median length | best success at the budget | best median at "
          "the "
          "budget |\n";
    md << "|---|---|---|---|---|---|\n";
    for (const auto& f : readoff) {
      if (f.scene != scene.name) continue;
      md << "| " << f.family << " | " << (f.earliest_s ? Seconds(*f.earliest_s) : "not reached")
         << " | " << (f.label.empty() ? "-" : "`" + f.label + "`") << " | "
         << (std::isfinite(f.median_length) ? Num(f.median_length) : "-") << " | "
         << Num(100 * f.success_at_budget) << "% | "
         << (std::isfinite(f.median_at_budget) ? Num(f.median_at_budget) : "-") << " |\n";
    }
    md << "\n";
    const std::string fig = "figures/budget_" + scene.name + ".png";
    if (std::find(figures.begin(), figures.end(), fig) != figures.end())
      md << "![equal-budget curves on " << scene.name << "](" << fig << ")\n\n";
  }
  return md.str();
}

std::string WriteWorkSection(const std::string& dir, const ExperimentInfo& info,
                             const std::vector<Run>& runs, const std::vector<std::string>& figures,
                             const BudgetCurveOptions& options) {
  const auto curves = WorkCurves(info, runs, options);
  {
    std::ofstream csv(dir + "/budget_work_curves.csv");
    csv << "scene,label,method,family,checks,runs,with_path,success_rate,median_length\n";
    for (const auto& c : curves) {
      for (const auto& p : c.points) {
        csv << Field(c.scene) << "," << Field(c.label) << "," << c.method << "," << c.family << ","
            << Num(p.checks) << "," << p.runs << "," << p.with_path << "," << Num(p.success_rate)
            << "," << Num(p.median_length) << "\n";
      }
    }
    if (!csv) throw std::runtime_error("cannot write " + dir + "/budget_work_curves.csv");
  }
  std::ostringstream md;
  if (curves.empty()) return md.str();  // records from before the checks were counted
  const auto readoff = ReadOffFamilies(curves, options);
  md << "## Equal work: which gives a better path for the same collision checks?\n\n";
  md << "The same curves against work instead of time (`budget_work_curves.csv`, "
        "`figures/budget_work_SCENE.png`): collision checks since the query, which planners and "
        "learners both spend (every validity query of a pose, a straight motion or an arc "
        "counts one; clearance queries and a learner's range sensing do not). A planner's "
        "checks are counted at its progress samples, a learner's at the end of each episode, "
        "its greedy rollout included, and every run's returned path holds from its total on. "
        "A learner that trains on a lattice checks the lattice's moves once, before its first "
        "episode, and then learns without checking: on this axis its disadvantage, where it "
        "has one, is its arithmetic, not its samples. The table reads off, per family, the "
        "fewest checks (on a grid of "
     << options.points_per_decade << " a decade from 10) at which one of its configurations has "
     << Num(100 * options.success_target) << "% success and a median within "
     << Num(100 * options.length_tolerance) << "% of the scene's best.\n\n";
  for (const auto& scene : info.scenes) {
    bool any = false;
    for (const auto& f : readoff) any |= f.scene == scene.name;
    if (!any) continue;
    md << "### " << scene.name << " (equal work)\n\n";
    md << "| family | fewest checks to " << Num(100 * options.success_target) << "% success within "
       << Num(100 * options.length_tolerance)
       << "% of the best | by | its median length |\n|---|---|---|---|\n";
    for (const auto& f : readoff) {
      if (f.scene != scene.name) continue;
      md << "| " << f.family << " | " << (f.earliest_s ? Num(*f.earliest_s) : "not reached")
         << " | " << (f.label.empty() ? "-" : "`" + f.label + "`") << " | "
         << (std::isfinite(f.median_length) ? Num(f.median_length) : "-") << " |\n";
    }
    md << "\n";
    const std::string fig = "figures/budget_work_" + scene.name + ".png";
    if (std::find(figures.begin(), figures.end(), fig) != figures.end())
      md << "![equal-work curves on " << scene.name << "](" << fig << ")\n\n";
  }
  return md.str();
}

}  // namespace planbench::results
