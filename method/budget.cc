#include "method/budget.h"

#include <cmath>

namespace planbench::method {

std::string Budget::Validate() const {
  if (!(time_limit_s > 0.0) || !std::isfinite(time_limit_s)) return "time_limit_s must be > 0";
  if (time_limit_s > kMaxTimeLimitS) {
    return "time_limit_s must be at most 1e6 s (about 11.6 days; the clock cannot represent "
           "much longer deadlines)";
  }
  if (max_episodes <= 0) return "max_episodes must be > 0";
  if (iterations < 0) return "iterations must be >= 0";
  if (!(memory_limit_mb > 0.0)) return "memory_limit_mb must be > 0";
  if (memory_limit_mb > kMaxMemoryLimitMb) return "memory_limit_mb must be at most 1e6 (1 TB)";
  return "";
}

namespace {
constexpr const char* kNames[] = {"exact",         "approximate",  "timeout", "infeasible",
                                  "invalid_start", "invalid_goal", "crash",   "collision"};
}

const char* ToString(Status status) { return kNames[static_cast<int>(status)]; }

std::optional<Status> StatusFromString(const std::string& name) {
  for (int i = 0; i < 8; ++i) {
    if (name == kNames[i]) return static_cast<Status>(i);
  }
  return std::nullopt;
}

}  // namespace planbench::method
