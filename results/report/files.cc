#include "results/report/sections.h"

namespace planbench::results::report {

void Files(ReportContext& ctx) {
  ctx.md << "## Files\n\n";
  ctx.md << "- `records.jsonl`: one run record a line (CONTRACTS.md)\n";
  ctx.md << "- `summary.csv` (every metric: runs, values, missing, mean, sd, median, CI), "
            "`statuses.csv`, `table1.csv`, `table2.csv`, `table1_hrl.csv`, `table2_hrl.csv`, "
            "`learners.csv`, `families.csv`, `claims.csv`\n";
  ctx.md << "- `ompl/*.log`: OMPL benchmark logs, one a scene\n";
  for (const auto& s : ctx.info.scenes) {
    if (s.moving.empty()) continue;
    ctx.md << "- `dynamic.csv`, `dynamic_speed.csv` (the moving-obstacle tables), "
              "`dynamic_figures.json` (what their figures draw)\n";
    break;
  }
  for (const auto& n : ctx.options.notes) ctx.md << "- " << n << "\n";
  if (!ctx.options.figures.empty()) {
    ctx.md << "- figures:";
    for (const auto& f : ctx.options.figures) ctx.md << " `" << f << "`";
    ctx.md << "\n";
  }
}

}  // namespace planbench::results::report
