#pragma once
/// The sections of DIR/report.md, one file each in results/report/: each appends its Markdown
/// to ctx.md and writes its CSVs into ctx.dir. WriteReport (results/report.cc) calls them in
/// the order of kSections there; a new section is a file here, its line below and its line
/// there.

#include "results/report_context.h"

namespace planbench::results::report {

/// The title, what ran, what is missing, and how to read a cell.
void Header(ReportContext& ctx);
/// Every configuration with its method, settings and budget: what each run was given.
void Configurations(ReportContext& ctx);
/// Every configuration's statuses per scene (statuses.csv).
void Statuses(ReportContext& ctx);
/// Per scene: every metric of every configuration (summary.csv), with the scene's figures.
void Scenes(ReportContext& ctx);
/// Tables 1 and 2 of the paper beside ours: q-learning's (table1.csv, table2.csv), then
/// hrl-ddpg's beside q-learning's (table1_hrl.csv, table2_hrl.csv).
void PaperTables(ReportContext& ctx);
/// Figures 8-9: the learners compared, and the paper's statements on them (learners.csv).
void LearnerComparison(ReportContext& ctx);
/// Sampling planners against learners, per scene (families.csv).
void Families(ReportContext& ctx);
/// Closed-loop runs among moving obstacles: per scene and configuration success, collisions
/// with movers and with static obstacles apart, timeouts, time to goal, SPL, separation, time
/// in danger and decision time (dynamic.csv); rates against the movers' speed with the best
/// family at each (dynamic_speed.csv); the data of the dynamic figures (dynamic_figures.json).
void MovingObstacles(ReportContext& ctx);
/// Sampling and learning on one time axis (results/budget_curves.h; budget_*.csv).
void EqualBudgets(ReportContext& ctx);
/// Train on some scenes, test on held-out ones (`train_scenes:` / `test_scenes:`): per label,
/// on the test scenes, success, collisions and path length over each scene's A* optimum, with
/// the training time apart from the queries' (generalisation.csv).
void Generalisation(ReportContext& ctx);
/// Planning again with what was learned: per query, a transferring method's planning time
/// with its loaded policy against rrt-star's time to its first solution on the same query, and
/// the median ratio over the queries with a bootstrap interval (amortised.csv).
void AmortisedPlanning(ReportContext& ctx);
/// The paper's directional claims, each on the scene of what it compares (claims.csv).
void Claims(ReportContext& ctx);
/// Claims 1-5 on every scene where all of an agent's Table 1 rows ran: per claim and agent,
/// the verdict on each scene and the count of scenes where it holds (claims_scenes.csv).
void ClaimsAcrossScenes(ReportContext& ctx);
/// The files of the run directory.
void Files(ReportContext& ctx);

}  // namespace planbench::results::report
