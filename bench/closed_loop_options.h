#pragma once
/// The options of a closed-loop run (bench/closed_loop.h): what RunSpec carries to a run.

#include <map>
#include <string>

namespace planbench::bench {

/// What the replanning executor assumes of the movers between two replans.
enum class Prediction {
  kCurrent,           ///< each stays where it is now
  kConstantVelocity,  ///< each goes on at its velocity measured over the last step
};

/// The closed-loop options: an experiment entry's `closed_loop:` mapping, `plan --closed-loop
/// key=value`. Every field has a default; Validate names a bad one.
struct ClosedLoopOptions {
  double control_dt = 0.1;      ///< seconds between decisions (simulated)
  double max_sim_time_s = 120;  ///< a run that has not reached the goal by then is a timeout
  /// false: simulated time ignores wall time (reproducible). true: a decision that took longer
  /// than control_dt keeps the last command for the time it overran, as on a robot.
  bool realtime = false;
  double safety_distance = 5.0;  ///< danger_time_s counts the time closer than this to a mover
  // The replanning executor (planners only).
  Prediction prediction = Prediction::kConstantVelocity;
  double horizon_s = 3.0;        ///< how far ahead the prediction sweeps the movers
  double replan_period_s = 1.0;  ///< simulated seconds between scheduled replans
  double replan_time_s = 0.2;    ///< wall-time budget of one planner call
  /// The planner plans for a robot this much larger than it is, so that the tracker may deviate
  /// from the plan by as much without touching a static obstacle (dropped where the robot is
  /// closer than that to one).
  double tracking_margin = 1.0;
  double lookahead = 3.0;  ///< the pure-pursuit tracker's lookahead distance, world units

  /// "" when valid, else the bad field and why.
  std::string Validate() const;
  /// Sets one option from text; "" or why not (an unknown key lists the valid ones).
  std::string Set(const std::string& key, const std::string& value);
  /// Every option as text, by name (the record's `closed_loop`).
  std::map<std::string, std::string> Values() const;
};

}  // namespace planbench::bench
