#pragma once
/// The one clock of the timings a record holds, beside the budget it measures against: a
/// Stopwatch (seconds since it started) and the deadline of a time limit, so that no method
/// writes its own `elapsed` lambda over std::chrono.

#include <algorithm>
#include <chrono>

namespace planbench::method {

/// The clock of every timing (monotonic: a wall-clock jump moves no deadline).
using Clock = std::chrono::steady_clock;

/// Seconds since t.
inline double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// The end of a budget of `seconds` from t0; a budget beyond a year (which the clock's 64-bit
/// nanoseconds would overflow near 292 years) is a year.
inline Clock::time_point DeadlineAfter(Clock::time_point t0, double seconds) {
  constexpr double kYear = 365.0 * 24 * 3600;
  return t0 + std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(std::min(seconds, kYear)));
}

/// Seconds since it was made (or since `start`).
class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  explicit Stopwatch(Clock::time_point start) : start_(start) {}
  double Seconds() const { return SecondsSince(start_); }
  /// Whether `seconds` have passed since the start.
  bool Passed(double seconds) const { return Seconds() >= seconds; }
  Clock::time_point start() const { return start_; }

 private:
  Clock::time_point start_;
};

}  // namespace planbench::method
