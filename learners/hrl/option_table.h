#pragma once
/// The high level's saved Q-table (`planbench-hrl-qtable/1`, the policy file layout of
/// learners/common/policy_file.h): the Q-values over (lattice state, option) of `hrl-ddpg`.
///
///   planbench-hrl-qtable/1
///   method hrl-ddpg
///   scene P1
///   shape NX NY HEADINGS ACTIONS STEP
///   goal X,Y,TOLERANCE           (the goal the table leads to)
///   setting KEY VALUE            (any number: the parameters it was trained with)
///   values N
///   one line per state: ACTIONS values, full precision
///
/// Unlike q-learning's table, which may be replayed on another scene of the same lattice (the
/// values are then the other scene's), a high-level table is what was learned about one scene
/// and goal: it is refused for another scene, goal or shape, naming both (the amortised planning
/// of issue 11 reuses the controller across scenes, and the table only for the same query).

#include <map>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/common/policy_file.h"

namespace planbench::learners {

/// A saved high-level table.
struct OptionTableFile {
  std::string method;
  std::string scene;
  PolicyShape shape;
  std::string goal;  ///< "X,Y,TOLERANCE" (GoalKey)
  std::map<std::string, std::string> settings;
  std::vector<double> values;  ///< shape.size() values, row-major (state, option)
};

/// How a problem's goal is written in the file ("5,195,2.5"): what must match to reuse a table.
std::string GoalKey(const geometry::Problem& problem);

/// The header of the table at `path` (what Validate checks of `policy`), reading the numbers
/// too; throws method::ConfigError(path, line, ...) on a missing or malformed file.
PolicyHeader ReadOptionTableHeader(const std::string& path);

/// Writes the table; throws method::ConfigError(path, 0, ...) when it cannot be written.
void SaveOptionTable(const std::string& path, const OptionTableFile& table);

/// Reads a table and checks that `method` saved it for `problem`'s scene and goal with shape
/// `expected`; any mismatch throws method::ConfigError naming both.
OptionTableFile LoadOptionTable(const std::string& path, const geometry::Problem& problem,
                                const PolicyShape& expected, const std::string& method);

}  // namespace planbench::learners
