#include "learners/common/schedule.h"

#include <algorithm>
#include <cmath>

namespace planbench::learners {

double Schedule::At(long episode) const {
  const double e = static_cast<double>(std::max(0L, episode));
  switch (shape) {
    case Shape::kConstant:
      return start;
    case Shape::kLinear:
      return e >= episodes ? end : start + (end - start) * (e / episodes);
    case Shape::kExponential:
      return end + (start - end) * std::exp(-e / episodes);
  }
  return start;
}

std::string Schedule::Validate() const {
  if (!std::isfinite(start) || !std::isfinite(end)) return "start and end must be finite";
  if (!(episodes > 0) || !std::isfinite(episodes)) return "episodes must be > 0";
  return "";
}

const char* ToString(Schedule::Shape shape) {
  switch (shape) {
    case Schedule::Shape::kConstant:
      return "constant";
    case Schedule::Shape::kLinear:
      return "linear";
    case Schedule::Shape::kExponential:
      return "exponential";
  }
  return "?";
}

bool ParseScheduleShape(const std::string& name, Schedule::Shape* shape) {
  for (auto s :
       {Schedule::Shape::kConstant, Schedule::Shape::kLinear, Schedule::Shape::kExponential}) {
    if (name == ToString(s)) {
      *shape = s;
      return true;
    }
  }
  return false;
}

}  // namespace planbench::learners
