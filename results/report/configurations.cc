#include "results/report/sections.h"

namespace planbench::results::report {

void Configurations(ReportContext& ctx) {
  ctx.md << "## Configurations and their budgets\n\n";
  ctx.md << "Each run of a configuration had this budget: the time limit (the runner kills a run "
            "at 1.2 times it plus a grace), the learners' training episode cap, and the memory "
            "limit of the run's address space.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : ctx.info.configs) {
    rows.push_back({c.label, Settings(c), c.family, Fmt(c.budget.time_limit_s),
                    std::to_string(c.budget.max_episodes), Fmt(c.budget.memory_limit_mb)});
  }
  ctx.md << Table({"label", "method and settings", "family", "time limit, s", "episode cap",
                   "memory limit, MB"},
                  rows);
}

}  // namespace planbench::results::report
