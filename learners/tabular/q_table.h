#pragma once
/// A tabular Q-function on the lattice MDP and its file format (`planbench-qtable/1`, text, the
/// policy file layout of learners/common/policy_file.h):
///
///   planbench-qtable/1
///   method q-learning
///   scene P1
///   shape NX NY HEADINGS ACTIONS STEP
///   setting KEY VALUE            (any number: the parameters it was trained with, for reading)
///   values N                     (N = NX * NY * HEADINGS * ACTIONS)
///   one line per state: ACTIONS values, full precision
///
/// The shape is what makes a table usable by a run: a table of another shape is refused.

#include <map>
#include <string>
#include <vector>

#include "learners/common/policy_file.h"

namespace planbench::learners {

/// The header of the table at `path` (what QLearningMethod::Validate checks of `policy`);
/// reads the numbers too, and throws method::ConfigError(path, line, ...) on a missing file or
/// a malformed header or body.
PolicyHeader ReadQTableHeader(const std::string& path);

/// A saved Q-table with its shape and the settings that produced it.
struct QTableFile {
  std::string method;
  std::string scene;
  PolicyShape shape;
  std::map<std::string, std::string> settings;
  std::vector<double> values;  ///< shape.size() values, row-major (state, action)
};

/// Writes the table; throws method::ConfigError(path, 0, ...) when the file cannot be written.
void SaveQTable(const std::string& path, const QTableFile& table);

/// Reads a table; throws method::ConfigError(path, line, ...) on a missing or malformed file.
QTableFile LoadQTable(const std::string& path);

/// Reads a table and checks that its shape is `expected` and that `method` saved it ("" for any
/// method); a wrong shape or method throws method::ConfigError naming both.
QTableFile LoadQTable(const std::string& path, const PolicyShape& expected,
                      const std::string& method = "");

}  // namespace planbench::learners
