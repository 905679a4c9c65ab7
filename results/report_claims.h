#pragma once
/// The claims' statistics in the report: a claim's verdict from its tests', and each test as a
/// row of report.md and of claims.csv. EvaluateTest, the test itself, is in results/report.h.

#include <string>
#include <vector>

#include "results/paper.h"
#include "results/report.h"
#include "results/report_format.h"

namespace planbench::results::report {

/// A claim's verdict from its tests': the worst of them, an opposite direction first; nullptr
/// when all hold.
const TestResult* Decisive(const std::vector<TestResult>& tests);
/// The verdict of Decisive's test; holds when all hold.
Verdict Combine(const std::vector<TestResult>& tests);
/// "opposite direction, p = 0.013": a verdict with the p-value that makes it.
std::string VerdictText(Verdict v, const TestResult* t);
/// The effect a verdict is judged on, with its interval: "0.091x [0.08x, 0.1x] (ratio of
/// medians)" or "-53.0% [-55.1%, -50.9%] (change of means)".
std::string EffectText(const TestResult& t);

/// A claim's tests on one scene, in the claim's order: EvaluateTest of each. The claims section
/// reads each claim on the scene of what it compares; the claims across scenes on every scene.
std::vector<TestResult> EvaluateClaim(const paper::Claim& claim, const std::string& scene,
                                      const std::vector<Run>& runs, const ExperimentInfo& info,
                                      const ReportOptions& options);

/// The header of a table of tests (TestRow's cells).
const std::vector<std::string>& TestHeader();
/// One test of report.md's tables: the paper's change beside ours, the test and its verdict.
std::vector<std::string> TestRow(const TestResult& t, const paper::Test& pt);

/// The header of claims.csv.
const std::vector<std::string>& ClaimCsvHeader();
/// One row of claims.csv per test of `claim` (`results`: its tests' results, in order).
void ClaimCsvRows(Csv& csv, const paper::Claim& claim, const std::vector<TestResult>& results);

}  // namespace planbench::results::report
