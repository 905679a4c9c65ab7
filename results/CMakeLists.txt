# Reports of experiments: statistics, Markdown and CSV tables, OMPL logs, figures (via Python).
# May depend on geometry only (DESIGN.md).
add_library(planbench_results
  budget_curves.cc experiment_info.cc ompl_log.cc paper.cc run.cc stats.cc tools.cc
  # The report: its formatting, context and claims' statistics, then one file a section.
  report.cc report_claims.cc report_context.cc report_format.cc
  report/amortised.cc report/claims.cc report/claims_scenes.cc report/configurations.cc
  report/dynamic.cc report/equal_budgets.cc report/families.cc report/files.cc
  report/generalisation.cc report/header.cc report/learners.cc report/paper_tables.cc report/scenes.cc report/statuses.cc)
add_library(planbench::results ALIAS planbench_results)
target_link_libraries(planbench_results PUBLIC planbench::method nlohmann_json::nlohmann_json)
target_compile_definitions(planbench_results PRIVATE
  PLANBENCH_FIGURES_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/figures.py")
install(FILES figures.py figures_dynamic.py DESTINATION share/planbench)
