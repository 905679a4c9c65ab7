#include "planners/sampling/ompl_support.h"

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/check_count.h"
#include "geometry/world.h"

namespace planbench::planners::sampling {
namespace {

std::mutex& OmplMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

void SetCentreBounds(const geometry::World& world, ompl::base::RealVectorBounds* bounds) {
  const geometry::Bounds& b = world.bounds();
  const double r = world.robot_radius();
  bounds->setLow(0, b.x_min + r);
  bounds->setHigh(0, b.x_max - r);
  bounds->setLow(1, b.y_min + r);
  bounds->setHigh(1, b.y_max - r);
}

bool EndsAreValid(const geometry::Problem& problem, method::MethodResult* result) {
  const geometry::World& world = *problem.world;
  if (world.IsValid(problem.start) && world.IsValid(problem.goal)) return true;
  result->status =
      world.IsValid(problem.start) ? method::Status::kInvalidGoal : method::Status::kInvalidStart;
  result->note = "the start or the goal point is not a valid pose";
  return false;
}

void SetStatusFromOmpl(const ompl::base::PlannerStatus& status,
                       const ompl::base::ProblemDefinition& pdef, method::MethodResult* result) {
  using method::Status;
  using ompl::base::PlannerStatus;
  switch (static_cast<PlannerStatus::StatusType>(status)) {
    case PlannerStatus::EXACT_SOLUTION:
    case PlannerStatus::APPROXIMATE_SOLUTION:
      if (status == PlannerStatus::EXACT_SOLUTION && pdef.hasExactSolution()) {
        result->status = Status::kExact;
      } else {
        result->status = Status::kTimeout;
        result->extra["approximate_distance"] = pdef.getSolutionDifference();
        result->note = "no exact solution within the budget; the best approximate one ends " +
                       std::to_string(pdef.getSolutionDifference()) +
                       " beyond the goal tolerance; no path returned";
      }
      return;
    case PlannerStatus::TIMEOUT:
      result->status = Status::kTimeout;
      return;
    case PlannerStatus::INVALID_START:
      result->status = Status::kInvalidStart;
      return;
    case PlannerStatus::INVALID_GOAL:
    case PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
      result->status = Status::kInvalidGoal;
      return;
    default:
      result->status = Status::kCrash;
      return;
  }
}

uint32_t OmplSeed(uint64_t seed) { return static_cast<uint32_t>(seed % 0xffffffffULL) + 1u; }

OmplRun::OmplRun(uint64_t seed) : lock_(OmplMutex()), ompl_seed_(OmplSeed(seed)) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::msg::OutputHandler* previous = ompl::msg::getOutputHandler();
  ompl::msg::noOutputHandler();  // the re-seeding complaint is expected here
  ompl::RNG::setSeed(ompl_seed_);
  ompl::msg::useOutputHandler(previous);
}

AnytimeMonitor::AnytimeMonitor(Clock::time_point start, double time_limit_s,
                               std::function<double()> best_cost, double poll_interval_s)
    : start_(start),
      // A budget beyond a year is a year (method::DeadlineAfter).
      deadline_(method::DeadlineAfter(start, time_limit_s)),
      overrun_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(std::clamp(0.1 * time_limit_s, 0.02, 3600.0)))),
      best_cost_(std::move(best_cost)),
      poll_interval_s_(poll_interval_s) {}

double AnytimeMonitor::Elapsed() const { return method::SecondsSince(start_); }

void AnytimeMonitor::Poll(double now_s) {
  const double cost = best_cost_();
  if (!std::isfinite(cost)) return;
  if (progress_.empty() || cost < progress_.back().best_cost)
    progress_.push_back({now_s, cost, Checks()});
}

double AnytimeMonitor::Checks() const { return static_cast<double>(geometry::CollisionChecks()); }

void AnytimeMonitor::Report(double cost) {
  std::lock_guard<std::mutex> lock(mutex_);
  reported_ = true;
  if (!std::isfinite(cost)) return;
  if (progress_.empty() || cost < progress_.back().best_cost)
    progress_.push_back({Elapsed(), cost, Checks()});
}

void AnytimeMonitor::Stopped(const char* why) {
  std::lock_guard<std::mutex> lock(gap_mutex_);
  if (stopped_by_.empty()) stopped_by_ = why;
}

bool AnytimeMonitor::ShouldStop(bool counts) {
  if (max_iterations_ > 0 && (counts ? ++calls_ : calls_.load()) > max_iterations_) {
    Stopped("iterations");
    return true;
  }
  const Clock::time_point now = Clock::now();
  if (now >= deadline_) {
    Stopped("time_limit");
    return true;
  }
  bool overruns = false;
  {
    // Stop when the planner's next look at its condition would come well after the deadline:
    // BIT* and ABIT* start a batch, PRM* a roadmap step, without looking (30-60 ms of ABIT* on
    // MovingAI's Berlin), so a condition that fires only at the deadline returns one such wait
    // past it. The forecast of the next wait is the second longest so far: a planner's own
    // long steps recur, while one preempted thread on a loaded machine would otherwise stop
    // every planner early. Waits that would overrun by less than the allowed overrun (20 ms or
    // a tenth of the budget, whichever is more: RRT*'s iterations, most preemptions) run to the
    // deadline, so that anytime planners spend their whole budget.
    std::lock_guard<std::mutex> lock(gap_mutex_);
    if (last_call_ != Clock::time_point{}) {
      const Clock::duration gap = now - last_call_;
      if (gap > longest_gap_) {
        second_gap_ = longest_gap_;
        longest_gap_ = gap;
      } else if (gap > second_gap_) {
        second_gap_ = gap;
      }
    }
    last_call_ = now;
    overruns = now + second_gap_ >= deadline_ + overrun_;
  }
  if (overruns) {
    Stopped("time_limit");
    return true;
  }
  if (!best_cost_) return false;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;  // the other thread is polling
  const double now_s = std::chrono::duration<double>(now - start_).count();
  if (now_s - last_poll_s_ >= poll_interval_s_) {
    last_poll_s_ = now_s;
    Poll(now_s);
  }
  return false;
}

void AnytimeMonitor::Finish(double final_cost, double time_s, method::MethodResult* result) {
  if (max_iterations_ > 0) {
    std::lock_guard<std::mutex> lock(gap_mutex_);
    result->stopped_by = stopped_by_;
    result->extra["condition_calls"] =
        static_cast<double>(std::min(calls_.load(), max_iterations_));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::isfinite(final_cost)) {
    // Planners print their best cost with a few digits; the returned path's exact cost then
    // replaces the last sample when they agree to that precision.
    if (!progress_.empty() &&
        std::abs(final_cost - progress_.back().best_cost) <= 1e-5 * final_cost) {
      progress_.back().best_cost = final_cost;  // its checks stay those of its time
    } else if (progress_.empty() || final_cost < progress_.back().best_cost) {
      progress_.push_back({time_s, final_cost, Checks()});
    }
  }
  if (progress_.empty()) return;
  result->convergence_time_s = progress_.front().time_s;
  result->last_improvement_s = progress_.back().time_s;
  if (best_cost_ || reported_) result->progress = progress_;
}

}  // namespace planbench::planners::sampling
