#pragma once
/// A tabular Q-function on the lattice MDP and its file format (`planbench-qtable/1`, text):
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

namespace planbench::learners {

/// What a Q-table's rows and columns mean.
struct QTableShape {
  int nx = 0, ny = 0;  ///< lattice points
  int headings = 1;
  int actions = 4;
  int step = 1;
  bool operator==(const QTableShape& o) const {
    return nx == o.nx && ny == o.ny && headings == o.headings && actions == o.actions &&
           step == o.step;
  }
  bool operator!=(const QTableShape& o) const { return !(*this == o); }
  long num_states() const { return static_cast<long>(nx) * ny * headings; }
  long size() const { return num_states() * actions; }
  /// "nx=40 ny=40 headings=1 actions=4 step=1".
  std::string ToString() const;
};

/// A saved Q-table with its shape and the settings that produced it.
struct QTableFile {
  std::string method;
  std::string scene;
  QTableShape shape;
  std::map<std::string, std::string> settings;
  std::vector<double> values;  ///< shape.size() values, row-major (state, action)
};

/// Writes the table; throws geometry::ConfigError(path, 0, ...) when the file cannot be written.
void SaveQTable(const std::string& path, const QTableFile& table);

/// Reads a table; throws geometry::ConfigError(path, line, ...) on a missing or malformed file.
QTableFile LoadQTable(const std::string& path);

/// Reads a table and checks that its shape is `expected`; a wrong shape throws
/// geometry::ConfigError naming both shapes.
QTableFile LoadQTable(const std::string& path, const QTableShape& expected);

}  // namespace planbench::learners
