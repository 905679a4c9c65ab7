#include "learners/common/lattice_driver.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "maps/scene.h"

namespace planbench::learners {
namespace {

/// An agent whose policy is fixed: one action everywhere. Train must not be called.
class FixedAgent : public LatticeAgent {
 public:
  FixedAgent(const LatticeMdp& mdp, int action) : roller_(mdp), action_(action) {}
  void Train(TrainingLog* /*log*/) override { throw std::logic_error("a given policy trains"); }
  const Rollout& GreedyRollout() override {
    return roller_.Run([this](int /*s*/) { return action_; });
  }
  double exploration_value() const override { return 0.0; }
  long max_episode_steps() const override { return 1; }

 private:
  GreedyRoller roller_;
  int action_;
};

/// The parts of a policy that is given (no file, no training).
class GivenParts : public LatticeSolveParts {
 public:
  explicit GivenParts(int action) : action_(action) {}
  LatticeAgent* MakeAgent(const LatticeMdp& mdp, Clock::time_point /*t0*/,
                          method::MethodResult* /*result*/) override {
    return agent_ = &agent_storage_.emplace(mdp, action_);
  }
  PolicyFileAdapter& policy_file() override { throw std::logic_error("no policy file"); }
  bool given() const override { return true; }
  void AfterGiven(method::MethodResult* result) override { AppendNote("given", result); }

 private:
  int action_;
  std::optional<FixedAgent> agent_storage_;
};

// A given policy is judged by the loaded policy's rule, never trained: a rollout that misses
// the goal is approximate (not timeout: there was no budget to run out of), with how it ends.
TEST(LatticeDriver, AGivenPolicyIsNotTrainedAndIsJudgedAsALoadedOne) {
  const maps::Scene scene = maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const geometry::Problem problem = scene.MakeProblem(scene.BuildWorld());
  LatticeLearnerOptions options = ConditionPreset(Condition::kM1);  // E, N, W, S
  const std::string none;
  GivenParts north(1);
  const auto r = SolveOnLattice(problem, method::Budget{}, {options, none, none, {}}, north);
  EXPECT_EQ(r.status, method::Status::kApproximate) << r.note;
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.learning_curve.empty());
  EXPECT_EQ(r.extra.count("episodes"), 0u) << "nothing was trained";
  // North from (5, 5): (5, 30) is the last point clear of the box [0, 40, 120, 55].
  EXPECT_EQ(r.extra.at("greedy_moves"), 5.0);
  EXPECT_EQ(r.note,
            "given; the given policy's greedy rollout does not reach the goal (it collides "
            "after 5 moves)");
}

}  // namespace
}  // namespace planbench::learners
