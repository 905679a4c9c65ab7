#include "results/report.h"

#include <fstream>
#include <set>
#include <stdexcept>
#include <tuple>

#include "results/report/sections.h"
#include "results/report_context.h"

namespace planbench::results {
namespace {

/// The sections of report.md in their order (results/report/sections.h), one a line so that
/// adding one adds a line here.
using Section = void (*)(report::ReportContext&);
// clang-format off
constexpr Section kSections[] = {
    report::Header,
    report::Configurations,
    report::Statuses,
    report::Scenes,
    report::PaperTables,
    report::LearnerComparison,
    report::Families,
    report::MovingObstacles,
    report::EqualBudgets,
    report::Generalisation,
    report::AmortisedPlanning,
    report::Claims,
    report::ClaimsAcrossScenes,
    report::Files,
};
// clang-format on

}  // namespace

std::string ReportOptions::Validate() const {
  const std::string bad = stats.Validate();
  if (!bad.empty()) return "stats: " + bad;
  if (!(alpha > 0.0 && alpha < 1.0)) return "alpha must be in (0, 1)";
  return "";
}

std::vector<Run> SelectRuns(const ExperimentInfo& info, const std::vector<Run>& records) {
  std::set<std::tuple<std::string, std::string, uint64_t>> planned, seen;
  for (const auto& r : info.runs) planned.insert({r.label, r.scene, r.seed});
  std::vector<Run> out;
  for (const auto& r : records) {
    const auto key = std::make_tuple(r.label, r.scene, r.seed);
    if (r.kind.empty() && planned.count(key) && seen.insert(key).second) out.push_back(r);
  }
  return out;
}

std::vector<Run> SelectTrainings(const ExperimentInfo& info, const std::vector<Run>& records) {
  std::set<std::tuple<std::string, std::string, uint64_t>> planned, seen;
  for (const auto& r : info.trainings) planned.insert({r.label, r.scene, r.seed});
  std::vector<Run> out;
  for (const auto& r : records) {
    const auto key = std::make_tuple(r.label, r.scene, r.seed);
    if (r.kind == "training" && planned.count(key) && seen.insert(key).second) out.push_back(r);
  }
  return out;
}

void WriteReport(const std::string& dir, const ExperimentInfo& info, const std::vector<Run>& runs,
                 const ReportOptions& options) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw std::runtime_error("report options: " + bad);
  report::ReportContext ctx(dir, info, runs, options);
  for (const Section section : kSections) section(ctx);
  std::ofstream out(dir + "/report.md");
  out << ctx.md.str();
  if (!out) throw std::runtime_error("cannot write " + dir + "/report.md");
}

}  // namespace planbench::results
