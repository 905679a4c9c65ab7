#pragma once
/// The progress line of `planbench run` on stderr (CONTRACTS.md): a bar redrawn in place, one
/// line per finished run, or nothing.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "method/stopwatch.h"

namespace planbench::bench {

/// How the runner reports progress.
enum class ProgressStyle { kAuto, kBar, kLines, kQuiet };

/// Seconds as "MM:SS", or "H:MM:SS" from an hour; "--:--" when negative or not finite (unknown).
std::string FormatClock(double s);

/// Progress on stderr: a bar redrawn in place on a terminal, one line per run otherwise. The
/// ETA uses each label's mean duration so far (the overall mean for labels not seen yet).
class Progress {
 public:
  /// kAuto picks a bar when stderr is a terminal, lines otherwise; `jobs` runs share the ETA.
  Progress(ProgressStyle style, int total, int jobs);

  /// Draws the first bar; `remaining_labels` holds one label per run still to do (for the ETA).
  void Start(const std::vector<std::string>& remaining_labels);

  /// Counts a finished run and prints its line (kLines) or redraws the bar.
  void Finished(const std::string& label, const std::string& scene, uint64_t seed,
                const std::string& status, bool solved, double seconds);

  /// Redraws the bar (its clocks move while runs are in flight).
  void Tick();

  /// Ends the bar's line.
  void End();

 private:
  using Clock = method::Clock;

  double Elapsed() const;
  double Eta() const;
  void Draw();

  ProgressStyle style_;
  int total_, jobs_;
  int done_ = 0, failures_ = 0, unsolved_ = 0;
  Clock::time_point start_ = Clock::now();
  std::map<std::string, std::pair<double, int>> durations_;
  std::vector<std::string> remaining_;
};

}  // namespace planbench::bench
