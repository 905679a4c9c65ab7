#include "results/budget_curves.h"
#include "results/report/sections.h"

namespace planbench::results::report {

void EqualBudgets(ReportContext& ctx) {
  ctx.md << WriteBudgetSection(ctx.dir, ctx.info, ctx.runs, ctx.options.figures);
  ctx.md << WriteWorkSection(ctx.dir, ctx.info, ctx.runs, ctx.options.figures);
}

}  // namespace planbench::results::report
