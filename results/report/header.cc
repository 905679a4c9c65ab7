#include <set>
#include <tuple>

#include "results/report/sections.h"

namespace planbench::results::report {

void Header(ReportContext& ctx) {
  ctx.md << "# planbench report: " << ctx.info.name << "\n\n";
  ctx.md << "Experiment `" << ctx.info.file << "`: " << ctx.info.runs.size() << " planned runs, "
         << ctx.runs.size() << " recorded, " << ctx.info.scenes.size() << " scenes, "
         << ctx.info.configs.size() << " configurations";
  if (ctx.options.wall_time_s >= 0)
    ctx.md << ", " << Fmt(ctx.options.wall_time_s) << " s wall time";
  ctx.md << ".\n\n";
  if (ctx.runs.size() < ctx.info.runs.size()) {
    ctx.md << "**" << ctx.info.runs.size() - ctx.runs.size()
           << " planned runs have no record yet** (an interrupted experiment: `planbench run ... "
              "--resume` finishes it; a partial merge of shards: the shards still to come):";
    std::set<std::tuple<std::string, std::string, uint64_t>> recorded;
    for (const auto& r : ctx.runs) recorded.insert({r.label, r.scene, r.seed});
    int listed = 0;
    for (const auto& r : ctx.info.runs) {
      if (recorded.count({r.label, r.scene, r.seed})) continue;
      if (++listed <= 50)
        ctx.md << (listed > 1 ? "," : "") << " `" << r.label << "` on " << r.scene << " seed "
               << r.seed;
    }
    if (listed > 50) ctx.md << " and " << listed - 50 << " more";
    ctx.md << ".\n\n";
  }
  if (!ctx.info.missing.empty()) {
    ctx.md << "**Asked for but not in this build** (left out of every table, and the claims that "
              "need them are not testable):\n\n";
    for (const auto& m : ctx.info.missing) {
      ctx.md << "- `" << m.label << "` (method `" << m.method << "`, " << m.where << ")\n";
    }
    ctx.md << "\n";
  }
  ctx.md << "How to read: every cell is the mean over the runs that have a value, with its "
         << Fmt(100 * ctx.options.stats.confidence)
         << "% percentile-bootstrap confidence interval (" << ctx.options.stats.resamples
         << " resamples, seed " << ctx.options.stats.seed
         << ") in brackets. A run without a value (not solved, not converged, no reward) is "
            "counted, never averaged: the cell then ends with (values/runs). `solved` counts runs "
            "whose path was re-checked from start to goal, collision-free. Path length is given in "
            "world units (the paper's px) and in lattice units (world units / lattice spacing, the "
            "unit of the paper's tables). Planning time of a learner includes its training. "
            "Standard deviations and medians are in `summary.csv`.\n\n";
}

}  // namespace planbench::results::report
