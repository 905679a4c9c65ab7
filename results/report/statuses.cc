#include <algorithm>

#include "results/report/sections.h"

namespace planbench::results::report {

void Statuses(ReportContext& ctx) {
  std::vector<std::string> statuses = {"exact",         "approximate",  "timeout", "infeasible",
                                       "invalid_start", "invalid_goal", "crash"};
  // A closed-loop run's collision (scenes with moving obstacles): a column only where one
  // happened, so that the tables of static experiments stay as they were.
  for (const auto& scene : ctx.info.scenes) {
    for (const ConfigInfo* c : ConfigsOn(ctx.info, scene.name)) {
      const Group& g = ctx.index.Find(scene.name, c->label);
      if (statuses.back() != "collision" &&
          std::any_of(g.begin(), g.end(), [](const Run* r) { return r->status == "collision"; }))
        statuses.push_back("collision");
    }
  }
  std::vector<std::vector<std::string>> rows;
  Csv csv(ctx.dir + "/statuses.csv", {"scene", "label", "method", "status", "count"});
  for (const auto& scene : ctx.info.scenes) {
    for (const ConfigInfo* c : ConfigsOn(ctx.info, scene.name)) {
      const Group& g = ctx.index.Find(scene.name, c->label);
      std::vector<std::string> row = {scene.name, c->label, std::to_string(g.size())};
      for (const auto& s : statuses) {
        const int n = static_cast<int>(
            std::count_if(g.begin(), g.end(), [&](const Run* r) { return r->status == s; }));
        row.push_back(n ? std::to_string(n) : "");
        if (n) csv.Row({scene.name, c->label, c->method, s, std::to_string(n)});
      }
      rows.push_back(row);
    }
  }
  ctx.md << "## Statuses\n\n";
  std::vector<std::string> header = {"scene", "label", "runs"};
  header.insert(header.end(), statuses.begin(), statuses.end());
  ctx.md << Table(header, rows);
}

}  // namespace planbench::results::report
