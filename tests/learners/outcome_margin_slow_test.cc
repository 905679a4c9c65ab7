// The margin of every learner outcome test (outcome_cases.h): each case over seeds 1-30 with
// twice its budget, so that the largest convergence count is seen even where it passes the
// budget. The case holds when all 30 converge on a collision-free path to the goal and its
// budget is at least twice the largest count: a build that takes another floating-point path
// is then, in effect, one more seed, and one more seed needs no more than the 30 did.
// One line a case goes to the output ("[ margin ] ..."): the table of the budgets' margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "outcome_cases.h"
#include "support/exact_geometry.h"

namespace planbench::testing {
namespace {

constexpr int kSeeds = 30;

class OutcomeMargin : public ::testing::TestWithParam<size_t> {};

std::string FreeOrWhy(const geometry::Problem& p, const geometry::Path& path, bool kinematic) {
  const double r = p.robot.radius;
  const auto& bounds = p.world->bounds();
  const auto& obstacles = p.world->obstacles();
  if (kinematic) return ExactTrajectoryCheck(path, r, bounds, obstacles);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    if (!ExactSegmentFree(path[i].position(), path[i + 1].position(), r, bounds, obstacles)) {
      return "segment " + std::to_string(i) + " collides";
    }
  }
  return "";
}

TEST_P(OutcomeMargin, EverySeedOfThirtyConvergesWithinHalfTheBudget) {
  const OutcomeCase& c = OutcomeCases()[GetParam()];
  const geometry::Problem problem = LoadOutcomeProblem(c.problem);
  std::vector<long> counts;
  std::vector<uint64_t> failed;
  const auto start = std::chrono::steady_clock::now();
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    auto m = MakeOutcomeMethod(c);
    ASSERT_EQ(m->Validate(), "") << c.name;
    const auto r = m->Solve(problem, OutcomeBudget(c, 2 * c.max_episodes), seed);
    if (r.status != method::Status::kExact || !r.convergence_episodes) {
      failed.push_back(seed);
      ADD_FAILURE() << c.name << " seed " << seed << ": " << r.note;
      continue;
    }
    counts.push_back(*r.convergence_episodes);
    ASSERT_FALSE(r.path.empty());
    EXPECT_TRUE(problem.InGoal(r.path.back())) << c.name << " seed " << seed;
    EXPECT_EQ(FreeOrWhy(problem, r.path, m->capabilities().kinematic), "")
        << c.name << " seed " << seed;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::sort(counts.begin(), counts.end());
  const long largest = counts.empty() ? 0 : counts.back();
  const double median =
      counts.empty() ? 0.0 : (counts[(counts.size() - 1) / 2] + counts[counts.size() / 2]) / 2.0;
  std::printf(
      "[ margin ] %-36s budget %5ld  converged %2zu/%d  median %7.1f  max %5ld  "
      "budget/max %5.2f  %.1f s\n",
      c.name.c_str(), c.max_episodes, counts.size(), kSeeds, median, largest,
      largest > 0 ? static_cast<double>(c.max_episodes) / largest : 0.0, seconds);
  std::fflush(stdout);
  EXPECT_TRUE(failed.empty()) << c.name << ": " << failed.size() << " of " << kSeeds
                              << " seeds did not converge within twice the budget";
  EXPECT_GE(c.max_episodes, 2 * largest)
      << c.name << ": the budget " << c.max_episodes << " is less than twice the largest "
      << "convergence count of " << kSeeds << " seeds, " << largest;
}

INSTANTIATE_TEST_SUITE_P(Cases, OutcomeMargin, ::testing::Range<size_t>(0, OutcomeCases().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           std::string n = OutcomeCases()[info.param].name;
                           std::replace_if(
                               n.begin(), n.end(), [](char ch) { return !std::isalnum(ch); }, '_');
                           return n;
                         });

}  // namespace
}  // namespace planbench::testing
