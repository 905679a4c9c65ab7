#include "results/report/sections.h"

namespace planbench::results::report {

void Scenes(ReportContext& ctx) {
  Csv csv(ctx.dir + "/summary.csv",
          {"scene", "label", "method", "family", "metric", "unit", "runs", "values", "missing",
           "solved", "mean", "sd", "median", "ci_low", "ci_high"});
  for (const auto& scene : ctx.info.scenes) {
    const auto configs = ConfigsOn(ctx.info, scene.name);
    ctx.md << "## Scene " << scene.name << "\n\n";
    ctx.md << "Source: " << scene.source << "; " << scene.obstacles.size() << " obstacles; start ("
           << Fmt(scene.start.x) << ", " << Fmt(scene.start.y) << "), goal (" << Fmt(scene.goal.x)
           << ", " << Fmt(scene.goal.y) << ") = lattice point " << LatticePoint(scene)
           << ", tolerance " << Fmt(scene.goal_tolerance) << ", lattice spacing "
           << Fmt(scene.lattice_spacing) << ".\n\n";
    const std::string figure = "figures/paths_" + scene.name + ".png";
    if (HasFigure(ctx.options, figure)) {
      ctx.md << "![paths on " << scene.name << "](" << figure << ")\n\n";
    }
    // Columns for the metrics that some configuration has a value of.
    std::vector<const MetricInfo*> metrics;
    for (const auto& m : Metrics()) {
      for (const ConfigInfo* c : configs) {
        if (!Present(ctx.index.Find(scene.name, c->label), m.key).empty()) {
          metrics.push_back(&m);
          break;
        }
      }
    }
    std::vector<std::string> header = {"label", "method", "solved"};
    for (const MetricInfo* m : metrics) header.push_back(MetricTitle(*m));
    std::vector<std::vector<std::string>> rows;
    for (const ConfigInfo* c : configs) {
      const Group& g = ctx.index.Find(scene.name, c->label);
      std::vector<std::string> row = {c->label, Settings(*c),
                                      SolvedCell(ctx.info, g, scene.name, c->label)};
      for (const MetricInfo* m : metrics)
        row.push_back(Cell(Summarize(Values(g, m->key), ctx.options.stats)));
      rows.push_back(row);
      for (const auto& m : Metrics()) {
        const Summary s = Summarize(Values(g, m.key), ctx.options.stats);
        csv.Row({scene.name, c->label, c->method, c->family, m.key, m.unit, std::to_string(s.runs),
                 std::to_string(s.values), std::to_string(s.missing), std::to_string(Successes(g)),
                 Num(s.mean), Num(s.sd), Num(s.median), Num(s.ci.low), Num(s.ci.high)});
      }
    }
    ctx.md << Table(header, rows);
    for (const char* kind : {"metrics_", "learning_", "anytime_"}) {
      const std::string f = std::string("figures/") + kind + scene.name + ".png";
      if (HasFigure(ctx.options, f)) {
        ctx.md << "![" << kind << scene.name << "](" << f << ")\n\n";
      }
    }
  }
}

}  // namespace planbench::results::report
