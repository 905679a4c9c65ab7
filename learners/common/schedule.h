#pragma once
/// Schedules of an exploration parameter (epsilon, temperature) over training episodes.

#include <string>

namespace planbench::learners {

/// A value that moves from `start` toward `end` as episodes pass.
struct Schedule {
  enum class Shape {
    kConstant,     ///< always start
    kLinear,       ///< start -> end over `episodes`, then end
    kExponential,  ///< end + (start - end) exp(-episode / episodes): `episodes` is the time
                   ///< constant
  };
  Shape shape = Shape::kExponential;
  double start = 1.0;
  double end = 0.0;
  double episodes = 100.0;

  /// The value at episode `episode` (0-based: the first episode gets `start`).
  double At(long episode) const;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// "constant", "linear", "exponential".
const char* ToString(Schedule::Shape shape);
/// Parses a name written by ToString; returns false on an unknown name.
bool ParseScheduleShape(const std::string& name, Schedule::Shape* shape);

}  // namespace planbench::learners
