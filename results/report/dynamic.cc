#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "geometry/moving.h"
#include "results/report/sections.h"

namespace planbench::results::report {

namespace {

using nlohmann::json;

/// The scenes with moving obstacles that have closed-loop runs, in the experiment's order.
std::vector<const geometry::SceneSpec*> DynamicScenes(const ReportContext& ctx) {
  std::set<std::string> driven;
  for (const Run& r : ctx.runs) {
    if (r.closed_loop) driven.insert(r.scene);
  }
  std::vector<const geometry::SceneSpec*> scenes;
  for (const auto& s : ctx.info.scenes) {
    if (!s.moving.empty() && driven.count(s.name)) scenes.push_back(&s);
  }
  return scenes;
}

/// A mover's speed in world units a second: its velocity's norm, or its speed along waypoints.
double MoverSpeed(const geometry::MovingObstacle& m) {
  return m.has_waypoints ? m.speed : std::hypot(m.velocity.x, m.velocity.y);
}

/// The fastest mover's speed over the robot's top speed (both wheels at max_wheel_speed).
double MoverSpeedRatio(const geometry::SceneSpec& scene) {
  double fastest = 0.0;
  for (const auto& m : scene.moving) fastest = std::max(fastest, MoverSpeed(m));
  return scene.robot.max_wheel_speed > 0 ? fastest / scene.robot.max_wheel_speed : NAN;
}

/// A scene's mover speed ratio as the tables print it (two decimals: generated scenes are
/// made at 0.25, 0.5 and 1.0 times the robot's top speed).
std::string RatioText(double r) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", r);
  return text;
}

/// What a set of closed-loop runs of one label did.
struct Outcome {
  int runs = 0, solved = 0, hit_mover = 0, hit_static = 0, timeout = 0, other = 0;
  std::vector<std::optional<double>> time_to_goal, spl;
  std::vector<double> separation, danger, decision_mean, decision_max;
  double overruns = 0.0, decisions = 0.0;

  void Add(const Run& r) {
    ++runs;
    const ClosedLoop& c = *r.closed_loop;
    if (r.solved) {
      ++solved;
    } else if (c.HitMover()) {
      ++hit_mover;
    } else if (c.HitStatic()) {
      ++hit_static;
    } else if (r.status == "timeout") {
      ++timeout;
    } else {
      ++other;
    }
    time_to_goal.push_back(r.solved ? c.time_to_goal_s : std::nullopt);
    spl.push_back(c.spl);
    if (c.min_separation) separation.push_back(*c.min_separation);
    danger.push_back(c.danger_time_s);
    if (c.decision_mean_s) decision_mean.push_back(*c.decision_mean_s);
    if (c.decision_max_s) decision_max.push_back(*c.decision_max_s);
    overruns += c.decision_overruns.value_or(0.0);
    decisions += c.decisions.value_or(0.0);
  }
  int collisions() const { return hit_mover + hit_static; }
};

/// The closed-loop runs of `label` on `scene`.
Outcome OutcomeOf(const ReportContext& ctx, const std::string& scene, const std::string& label) {
  Outcome o;
  for (const Run* r : ctx.index.Find(scene, label)) {
    if (r->closed_loop) o.Add(*r);
  }
  return o;
}

/// "k/n [low, high]": a count with its proportion's Wilson interval, as percentages.
std::string RateCell(int k, int n, double confidence) {
  if (n == 0) return "-";
  const Interval ci = WilsonInterval(k, n, confidence);
  char text[96];
  std::snprintf(text, sizeof text, "%d/%d [%.0f%%, %.0f%%]", k, n, 100 * ci.low, 100 * ci.high);
  return text;
}

double MinOf(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
}
double MaxOf(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

/// The per-scene tables and dynamic.csv.
void SceneTables(ReportContext& ctx, const std::vector<const geometry::SceneSpec*>& scenes) {
  Csv csv(ctx.dir + "/dynamic.csv", {"scene",
                                     "mover_speed_ratio",
                                     "label",
                                     "method",
                                     "family",
                                     "runs",
                                     "solved",
                                     "collisions_moving",
                                     "collisions_static",
                                     "timeouts",
                                     "other",
                                     "time_to_goal_mean_s",
                                     "time_to_goal_ci_low",
                                     "time_to_goal_ci_high",
                                     "spl_mean",
                                     "spl_ci_low",
                                     "spl_ci_high",
                                     "min_separation_least",
                                     "min_separation_median",
                                     "danger_time_mean_s",
                                     "decision_time_mean_s",
                                     "decision_time_max_s",
                                     "decisions",
                                     "decision_overruns"});
  for (const geometry::SceneSpec* scene : scenes) {
    const double ratio = MoverSpeedRatio(*scene);
    ctx.md << "### " << scene->name << "\n\n"
           << scene->moving.size() << " moving obstacle" << (scene->moving.size() == 1 ? "" : "s")
           << ", the fastest at " << RatioText(ratio) << " times the robot's top speed ("
           << Fmt(scene->robot.max_wheel_speed) << " world units/s).\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const ConfigInfo* c : ConfigsOn(ctx.info, scene->name)) {
      const Outcome o = OutcomeOf(ctx, scene->name, c->label);
      if (o.runs == 0) continue;
      const Summary ttg = Summarize(o.time_to_goal, ctx.options.stats);
      const Summary spl = Summarize(o.spl, ctx.options.stats);
      rows.push_back(
          {c->label, RateCell(o.solved, o.runs, ctx.options.stats.confidence),
           std::to_string(o.hit_mover), std::to_string(o.hit_static),
           std::to_string(o.timeout) + (o.other ? " (+" + std::to_string(o.other) + " other)" : ""),
           Cell(ttg), Cell(spl),
           o.separation.empty()
               ? "-"
               : Fmt(MinOf(o.separation)) + " (median " + Fmt(Median(o.separation)) + ")",
           Fmt(Mean(o.danger)),
           o.decision_mean.empty()
               ? "-"
               : Fmt(1e3 * Mean(o.decision_mean)) + " / " + Fmt(1e3 * MaxOf(o.decision_max)),
           Fmt(o.overruns)});
      csv.Row({scene->name,
               Num(ratio),
               c->label,
               c->method,
               c->family,
               std::to_string(o.runs),
               std::to_string(o.solved),
               std::to_string(o.hit_mover),
               std::to_string(o.hit_static),
               std::to_string(o.timeout),
               std::to_string(o.other),
               Num(ttg.values ? ttg.mean : NAN),
               Num(ttg.values ? ttg.ci.low : NAN),
               Num(ttg.values ? ttg.ci.high : NAN),
               Num(spl.values ? spl.mean : NAN),
               Num(spl.values ? spl.ci.low : NAN),
               Num(spl.values ? spl.ci.high : NAN),
               Num(MinOf(o.separation)),
               Num(o.separation.empty() ? NAN : Median(o.separation)),
               Num(Mean(o.danger)),
               Num(o.decision_mean.empty() ? NAN : Mean(o.decision_mean)),
               Num(MaxOf(o.decision_max)),
               Num(o.decisions),
               Num(o.overruns)});
    }
    ctx.md << Table({"configuration", "success [95% CI]", "hit a mover", "hit static / bounds",
                     "timeouts", "time to goal, s", "SPL", "least separation", "danger time, s",
                     "decision ms: mean / max", "overruns"},
                    rows);
    for (const char* kind : {"dynamic_traj_", "dynamic_"}) {
      const std::string png = std::string("figures/") + kind + scene->name + ".png";
      const std::string gif = std::string("figures/") + kind + scene->name + ".gif";
      if (HasFigure(ctx.options, png))
        ctx.md << "![" << kind << scene->name << "](" << png << ")\n\n";
      if (HasFigure(ctx.options, gif))
        ctx.md << "Animation of one seed: [" << gif << "](" << gif << ")\n\n";
    }
  }
}

/// Success and collision rates against the movers' speed, per label (dynamic_speed.csv), and
/// per speed the family whose best configuration succeeds most often.
void SpeedTable(ReportContext& ctx, const std::vector<const geometry::SceneSpec*>& scenes) {
  std::map<std::string, std::vector<const geometry::SceneSpec*>> by_ratio;  // "0.25" -> scenes
  std::map<std::string, double> ratio_value;
  for (const auto* s : scenes) {
    const double r = MoverSpeedRatio(*s);
    by_ratio[RatioText(r)].push_back(s);
    ratio_value[RatioText(r)] = r;
  }
  std::vector<const ConfigInfo*> configs;
  for (const auto& c : ctx.info.configs) {
    for (const auto* s : scenes) {
      if (!ctx.index.Find(s->name, c.label).empty()) {
        configs.push_back(&c);
        break;
      }
    }
  }
  const double conf = ctx.options.stats.confidence;
  Csv csv(
      ctx.dir + "/dynamic_speed.csv",
      {"mover_speed_ratio", "scenes", "label", "method", "family", "runs", "solved",
       "success_ci_low", "success_ci_high", "collisions", "collision_ci_low", "collision_ci_high"});
  std::vector<std::vector<std::string>> rows, best_rows;
  for (const auto& [text, group] : by_ratio) {
    // family -> (best success rate, its label and counts)
    struct Best {
      double rate = -1;
      std::string label;
      int k = 0, n = 0;
    };
    std::map<std::string, Best> best;
    std::string names;
    for (const auto* s : group) names += (names.empty() ? "" : ", ") + s->name;
    for (const ConfigInfo* c : configs) {
      Outcome total;
      for (const auto* s : group) {
        for (const Run* r : ctx.index.Find(s->name, c->label)) {
          if (r->closed_loop) total.Add(*r);
        }
      }
      if (total.runs == 0) continue;
      const Interval sci = WilsonInterval(total.solved, total.runs, conf);
      const Interval cci = WilsonInterval(total.collisions(), total.runs, conf);
      rows.push_back({text, c->label, RateCell(total.solved, total.runs, conf),
                      RateCell(total.collisions(), total.runs, conf)});
      csv.Row({Num(ratio_value[text]), names, c->label, c->method, c->family,
               std::to_string(total.runs), std::to_string(total.solved), Num(sci.low),
               Num(sci.high), std::to_string(total.collisions()), Num(cci.low), Num(cci.high)});
      const double rate = static_cast<double>(total.solved) / total.runs;
      Best& b = best[c->family];
      if (rate > b.rate) b = {rate, c->label, total.solved, total.runs};
    }
    // The family of the best configuration, and whether the runner-up's interval overlaps it.
    std::vector<std::pair<std::string, Best>> ranked(best.begin(), best.end());
    std::sort(ranked.begin(), ranked.end(),
              [](const auto& a, const auto& b) { return a.second.rate > b.second.rate; });
    if (ranked.empty()) continue;
    const auto& [family, top] = ranked.front();
    if (top.k == 0) {  // no family is best where none reaches the goal
      best_rows.push_back({text, names, "none", "-", "no configuration reached the goal", "-"});
      continue;
    }
    std::string verdict = "only family";
    if (ranked.size() > 1) {
      const auto& [second_family, second] = ranked[1];
      const Interval a = WilsonInterval(top.k, top.n, conf);
      const Interval b = WilsonInterval(second.k, second.n, conf);
      verdict = (second.rate == top.rate ? "tied with "
                 : a.low > b.high        ? "ahead of "
                                         : "not separated from ") +
                second_family + " (" + second.label + ", " + RateCell(second.k, second.n, conf) +
                ")";
    }
    best_rows.push_back({text, names, family, top.label, RateCell(top.k, top.n, conf), verdict});
  }
  ctx.md << "### Against the movers' speed\n\n"
            "Each scene's mover speed is its fastest mover's over the robot's top speed. Rates "
            "pool the scenes of one speed; the intervals are Wilson's ("
         << Fmt(100 * conf) << "%).\n\n"
         << Table({"mover speed", "configuration", "success", "collisions"}, rows);
  ctx.md << "Best family at each speed (by its best configuration's success; *ahead* when the "
            "two intervals do not overlap):\n\n"
         << Table({"mover speed", "scenes", "best family", "configuration", "success",
                   "against the next family"},
                  best_rows);
  if (HasFigure(ctx.options, "figures/dynamic_rates.png"))
    ctx.md << "![success and collisions against mover speed](figures/dynamic_rates.png)\n\n";
}

/// dynamic_figures.json for results/figures.py: per dynamic scene, the movers' shapes at t = 0
/// and their displacements at the control steps of one seed's runs, and those runs'
/// trajectories. The seed is the lowest that every label driven there has.
void FigureData(const ReportContext& ctx, const std::vector<const geometry::SceneSpec*>& scenes) {
  json out = json::array();
  for (const auto* s : scenes) {
    std::map<std::string, std::map<uint64_t, const Run*>> by_label;
    for (const Run& r : ctx.runs) {
      if (r.scene == s->name && r.closed_loop) by_label[r.label][r.seed] = &r;
    }
    std::optional<uint64_t> seed;
    for (const auto& [label, seeds] : by_label) {
      for (const auto& [candidate, run] : seeds) {
        bool everywhere = true;
        for (const auto& [other, others] : by_label) everywhere &= others.count(candidate) > 0;
        if (everywhere && (!seed || candidate < *seed)) seed = candidate;
      }
    }
    if (!seed) continue;
    json runs = json::array();
    double horizon = 0.0, dt = INFINITY;
    for (const ConfigInfo* c : ConfigsOn(ctx.info, s->name)) {
      const auto it = by_label.find(c->label);
      if (it == by_label.end()) continue;
      const Run& r = *it->second.at(*seed);
      json trajectory = json::array();
      const auto& samples = r.closed_loop->trajectory;
      for (size_t i = 0; i < samples.size(); ++i) {
        trajectory.push_back({samples[i].x, samples[i].y, samples[i].theta, samples[i].t});
        if (i > 0 && samples[i].t > samples[i - 1].t)
          dt = std::min(dt, samples[i].t - samples[i - 1].t);
      }
      if (!samples.empty()) horizon = std::max(horizon, samples.back().t);
      runs.push_back({{"label", c->label},
                      {"status", r.status},
                      {"collision", r.closed_loop->collision_obstacle},
                      {"trajectory", trajectory}});
    }
    if (!std::isfinite(dt)) dt = 0.1;
    json times = json::array(), movers = json::array();
    const long steps = std::min(5000L, static_cast<long>(std::ceil(horizon / dt - 1e-9)));
    for (long k = 0; k <= steps; ++k) times.push_back(std::min(horizon, k * dt));
    for (size_t m = 0; m < s->moving.size(); ++m) {
      const geometry::MoverPath path(s->moving[m], s->bounds);
      json offsets = json::array();
      for (const auto& t : times) {
        const geometry::Vec2 d = path.Offset(t.get<double>());
        offsets.push_back({d.x, d.y});
      }
      movers.push_back({{"name", "moving " + std::to_string(m)},
                        {"description", geometry::DescribeShape(s->moving[m].shape)},
                        {"offsets", offsets}});
    }
    out.push_back({{"scene", s->name},
                   {"seed", *seed},
                   {"mover_speed_ratio", MoverSpeedRatio(*s)},
                   {"times", times},
                   {"movers", movers},
                   {"runs", runs}});
  }
  std::ofstream f(ctx.dir + "/dynamic_figures.json");
  f << out.dump() << "\n";
  if (!f) throw std::runtime_error("cannot write " + ctx.dir + "/dynamic_figures.json");
}

}  // namespace

void MovingObstacles(ReportContext& ctx) {
  const auto scenes = DynamicScenes(ctx);
  if (scenes.empty()) return;
  ctx.md << "## Moving obstacles\n\n"
            "Runs on scenes whose obstacles move are driven in closed loop: the robot is "
            "simulated at its control step through the exact kinematics, and a run ends at the "
            "goal, at the first contact with an obstacle (its status `collision`) or at the "
            "simulated time limit (`timeout`). *Hit a mover* and *hit static / bounds* split the "
            "collisions by what was touched; *time to goal* is simulated time over the solved "
            "runs; *SPL* is success weighted by the static optimum's length over the driven "
            "length (Anderson et al. 2018), 0 for a failed run; *least separation* is the "
            "smallest distance between the robot's disc and a mover's edge over the runs (and "
            "its median over them); *danger time* the mean simulated time spent closer than "
            "`safety_distance`; *decision ms* the wall time a method took to choose one control "
            "(mean of the runs' means, and the largest), and *overruns* the decisions that took "
            "longer than the control step, summed over the runs.\n\n";
  SceneTables(ctx, scenes);
  SpeedTable(ctx, scenes);
  FigureData(ctx, scenes);
}

}  // namespace planbench::results::report
