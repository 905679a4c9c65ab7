#include "bench/test_methods.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "geometry/world.h"
#include "method/errors.h"
#include "method/stopwatch.h"

namespace planbench::bench {
namespace {

using method::Clock;

/// The straight segment from start to goal when it is collision-free; no path otherwise. An
/// optional delay lets tests interrupt an experiment between runs.
class StraightLine : public method::Method {
 public:
  struct Options {
    double delay_s = 0.0;  ///< seconds to sleep before answering
    /// A method made worse on purpose (the tests of `planbench compare`): the path bends
    /// sideways through a point this far off the line's midpoint.
    double detour = 0.0;
    int unsolved_seeds = 0;  ///< seeds below this answer "infeasible" (a success-rate drop)
  };
  StraightLine() {
    params().Declare("delay_s", &options_.delay_s, "seconds to sleep before answering",
                     method::Within(0.0, 60.0));
    params().Declare("detour", &options_.detour,
                     "world units the path bends off the straight line (a worse path on purpose)",
                     method::Within(0.0, 1000.0));
    params().Declare("unsolved_seeds", &options_.unsolved_seeds,
                     "seeds below this are not solved (a lower success rate on purpose)",
                     method::IntWithin(0, 1000000));
  }
  std::string name() const override { return "test-straight"; }
  method::Capabilities capabilities() const override {
    method::Capabilities c;
    c.test_double = true;
    return c;
  }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget&,
                             uint64_t seed) override {
    const auto t0 = Clock::now();
    if (options_.delay_s > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.delay_s));
    method::MethodResult r;
    const geometry::Pose2 goal{problem.goal.x, problem.goal.y, problem.start.theta};
    // Perpendicular to the line, through its midpoint.
    const double dx = goal.x - problem.start.x, dy = goal.y - problem.start.y;
    const double norm = std::max(1e-9, std::hypot(dx, dy));
    const geometry::Pose2 bend{(problem.start.x + goal.x) / 2 - dy / norm * options_.detour,
                               (problem.start.y + goal.y) / 2 + dx / norm * options_.detour, 0.0};
    const bool bent = options_.detour > 0.0;
    if (seed < static_cast<uint64_t>(options_.unsolved_seeds)) {
      r.status = method::Status::kInfeasible;
      r.note = "unsolved on purpose (unsolved_seeds)";
    } else if (bent ? problem.world->IsMotionValid(problem.start, bend) &&
                          problem.world->IsMotionValid(bend, goal)
                    : problem.world->IsMotionValid(problem.start, goal)) {
      r.status = method::Status::kExact;
      r.path =
          bent ? geometry::Path{problem.start, bend, goal} : geometry::Path{problem.start, goal};
      geometry::AssignSegmentHeadings(r.path);
      r.path.front() = problem.start;
    } else {
      r.status = method::Status::kInfeasible;
      r.note = "the straight line from start to goal collides";
    }
    r.planning_time_s = method::SecondsSince(t0);
    return r;
  }

 private:
  Options options_;
};

/// Dies the way a buggy method would: a segmentation fault, an abort, an exception or exit(3).
class Crash : public method::Method {
 public:
  enum class Mode { kSegfault, kAbort, kThrow, kExit };
  struct Options {
    Mode mode = Mode::kSegfault;
  };
  Crash() {
    params().DeclareChoice<Mode>("mode", &options_.mode, "how to die",
                                 {{"segfault", Mode::kSegfault},
                                  {"abort", Mode::kAbort},
                                  {"throw", Mode::kThrow},
                                  {"exit", Mode::kExit}});
  }
  std::string name() const override { return "test-crash"; }
  method::Capabilities capabilities() const override {
    method::Capabilities c;
    c.test_double = true;
    return c;
  }
  method::MethodResult Solve(const geometry::Problem&, const method::Budget&, uint64_t) override {
    if (options_.mode == Mode::kAbort) {
      std::fputs("test-crash: aborting on purpose\n", stderr);
      std::abort();
    }
    if (options_.mode == Mode::kThrow) throw std::runtime_error("test-crash: thrown on purpose");
    if (options_.mode == Mode::kExit) std::exit(3);
    std::raise(SIGSEGV);
    return {};
  }

 private:
  Options options_;
};

/// Loops forever, ignoring its budget: only the runner's timer ends it.
class Hang : public method::Method {
 public:
  std::string name() const override { return "test-hang"; }
  method::Capabilities capabilities() const override {
    method::Capabilities c;
    c.test_double = true;
    return c;
  }
  method::MethodResult Solve(const geometry::Problem&, const method::Budget&, uint64_t) override {
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
};

/// Allocates and touches memory in 8 MB blocks until the allocation fails (the runner's
/// address-space limit) or the process is killed.
class Hog : public method::Method {
 public:
  std::string name() const override { return "test-hog"; }
  method::Capabilities capabilities() const override {
    method::Capabilities c;
    c.test_double = true;
    return c;
  }
  method::MethodResult Solve(const geometry::Problem&, const method::Budget&, uint64_t) override {
    std::vector<std::unique_ptr<char[]>> blocks;
    constexpr size_t kBlock = size_t{8} << 20;
    for (;;) {
      blocks.emplace_back(new char[kBlock]);
      std::memset(blocks.back().get(), 1, kBlock);
    }
  }
};

/// Trains across scenes without a learner, so that the runner's train_scenes side is tested on
/// its own: Train learns one number from the train problems, the mean start-goal distance, and
/// saves it with the count of problems; Solve, with that file as `policy`, drives the straight
/// line when it is free and reports what it loaded (extra: trained_problems, learned_mean_length).
class Transfer : public method::Method {
 public:
  struct Options {
    std::string policy;          ///< the file Train saved; "" trains nothing (the straight line)
    double train_delay_s = 0.0;  ///< seconds Train sleeps (the tests' interrupt and time-outs)
    int failed_seeds = 0;        ///< seeds below this fail their training (nothing saved)
  };
  Transfer() {
    params().Declare("policy", &options_.policy, "the file Train saved (mean start-goal distance)");
    params().Declare("train_delay_s", &options_.train_delay_s, "seconds Train sleeps first",
                     method::Within(0.0, 60.0));
    params().Declare("failed_seeds", &options_.failed_seeds,
                     "seeds below this fail their training on purpose (nothing saved)",
                     method::IntWithin(0, 1000000));
  }
  std::string name() const override { return "test-transfer"; }
  method::Capabilities capabilities() const override {
    method::Capabilities c;
    c.learns = true;
    c.transfers = true;
    c.test_double = true;
    return c;
  }
  std::string Validate() const override {
    if (options_.policy.empty()) return "";
    try {
      Load();
    } catch (const method::ConfigError& e) {
      return std::string("policy: ") + e.what();
    }
    return "";
  }

  method::TrainingResult Train(const std::vector<const geometry::Problem*>& problems,
                               const method::Budget& budget, uint64_t seed,
                               const std::string& save_path) override {
    const auto t0 = Clock::now();
    method::TrainingResult r;
    if (options_.train_delay_s > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.train_delay_s));
    if (seed < static_cast<uint64_t>(options_.failed_seeds)) {
      r.status = method::Status::kInfeasible;
      r.note = "training failed on purpose (failed_seeds)";
      r.train_s = method::SecondsSince(t0);
      return r;
    }
    double sum = 0.0;
    for (const geometry::Problem* p : problems) {
      sum += std::hypot(p->goal.x - p->start.x, p->goal.y - p->start.y);
      r.learning_curve.push_back({static_cast<long>(r.learning_curve.size()) + 1,
                                  method::SecondsSince(t0), 0.0, 1, true, std::nullopt,
                                  std::nullopt});
    }
    const double mean = problems.empty() ? 0.0 : sum / static_cast<double>(problems.size());
    std::ofstream out(save_path);
    out.precision(17);
    out << "planbench-test-transfer/1\nproblems " << problems.size() << "\nmean_length " << mean
        << "\n";
    if (!out) {
      r.note = "cannot write " + save_path;
      return r;  // kCrash: nothing saved
    }
    r.status = method::SecondsSince(t0) > budget.time_limit_s ? method::Status::kTimeout
                                                              : method::Status::kExact;
    r.episodes = static_cast<long>(problems.size());
    r.extra["mean_length"] = mean;
    r.train_s = method::SecondsSince(t0);
    return r;
  }

  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget&,
                             uint64_t) override {
    const auto t0 = Clock::now();
    method::MethodResult r;
    if (!options_.policy.empty()) {
      const auto [problems, mean] = Load();
      r.extra["trained_problems"] = static_cast<double>(problems);
      r.extra["learned_mean_length"] = mean;
    }
    const geometry::Pose2 goal{problem.goal.x, problem.goal.y, problem.start.theta};
    if (problem.world->IsMotionValid(problem.start, goal)) {
      r.status = method::Status::kExact;
      r.path = {problem.start, goal};
      geometry::AssignSegmentHeadings(r.path);
      r.path.front() = problem.start;
    } else {
      r.status = method::Status::kInfeasible;
      r.note = "the straight line from start to goal collides";
    }
    r.planning_time_s = method::SecondsSince(t0);
    return r;
  }

 private:
  /// The saved (count of problems, mean distance); throws ConfigError naming the file.
  std::pair<long, double> Load() const {
    std::ifstream in(options_.policy);
    if (!in) throw method::ConfigError(options_.policy, 0, "cannot open file");
    std::string format, key1, key2;
    long problems = -1;
    double mean = 0.0;
    in >> format >> key1 >> problems >> key2 >> mean;
    if (!in || format != "planbench-test-transfer/1" || key1 != "problems" ||
        key2 != "mean_length" || problems < 0) {
      throw method::ConfigError(options_.policy, 1, "not a test-transfer policy file");
    }
    return {problems, mean};
  }

  Options options_;
};

template <typename T>
std::unique_ptr<method::Method> Make() {
  return std::make_unique<T>();
}

}  // namespace

bool TestMethodsEnabled() {
  const char* v = std::getenv("PLANBENCH_TEST_METHODS");
  return v && std::strcmp(v, "1") == 0;
}

std::vector<method::MethodInfo> TestMethods() {
  return {
      {"test-straight", "(test only) the straight start-goal segment when it is free",
       &Make<StraightLine>},
      {"test-crash", "(test only) crashes: segfault, abort, throw or exit", &Make<Crash>},
      {"test-hang", "(test only) loops forever, ignoring its budget", &Make<Hang>},
      {"test-hog", "(test only) allocates memory until it fails", &Make<Hog>},
      {"test-transfer",
       "(test only) trains across scenes (learns the mean start-goal distance), then the "
       "straight line",
       &Make<Transfer>},
  };
}

}  // namespace planbench::bench
