#include "learners/hrl/option_table.h"

#include <fstream>

#include "method/errors.h"
#include "method/params.h"

namespace planbench::learners {
namespace {

const PolicyFormat& OptionTableFormat() {
  static const PolicyFormat kFormat{
      "planbench-hrl-qtable/1", "high-level Q-table", "values", {"goal"}, {"goal"}};
  return kFormat;
}

PolicyHeader Open(const std::string& path, std::ifstream* in, int* line) {
  return RequireTableSize(path, OpenPolicyFile(path, OptionTableFormat(), in, line));
}

}  // namespace

std::string GoalKey(const geometry::Problem& problem) {
  return method::FormatNumber(problem.goal.x) + "," + method::FormatNumber(problem.goal.y) + "," +
         method::FormatNumber(problem.goal_tolerance);
}

PolicyHeader ReadOptionTableHeader(const std::string& path) {
  // The whole file: a damaged number is then refused before any run, not by Solve.
  std::ifstream in;
  int line = 0;
  const PolicyHeader h = Open(path, &in, &line);
  ReadPolicyNumbers<double>(in, path, h, h.shape.actions, &line);
  return h;
}

void SaveOptionTable(const std::string& path, const OptionTableFile& table) {
  PolicyHeader h;
  h.method = table.method;
  h.scene = table.scene;
  h.shape = table.shape;
  h.keys["goal"] = table.goal;
  h.settings = table.settings;
  WritePolicyFile(path, OptionTableFormat(), h, table.values, table.shape.actions);
}

OptionTableFile LoadOptionTable(const std::string& path, const geometry::Problem& problem,
                                const PolicyShape& expected, const std::string& method) {
  std::ifstream in;
  int line = 0;
  const PolicyHeader h = Open(path, &in, &line);
  CheckPolicyMethod(path, h, method);
  if (h.scene != problem.scene_name) {
    throw method::ConfigError(path, 0,
                              "the high-level Q-table was learned on scene '" + h.scene +
                                  "' but this run is on scene '" + problem.scene_name +
                                  "' (a high-level table is reused only for its own scene and "
                                  "goal; the controller is what transfers)");
  }
  const std::string goal = GoalKey(problem);
  if (h.keys.at("goal") != goal) {
    throw method::ConfigError(path, 0,
                              "the high-level Q-table leads to goal " + h.keys.at("goal") +
                                  " but this run's goal is " + goal);
  }
  if (h.shape != expected) {
    throw method::ConfigError(path, 0,
                              "the high-level Q-table has shape " + h.shape.ToString() +
                                  " but this run needs " + expected.ToString() +
                                  " (load it with the actions, step and headings it was "
                                  "trained with)");
  }
  OptionTableFile t;
  t.method = h.method;
  t.scene = h.scene;
  t.shape = h.shape;
  t.goal = h.keys.at("goal");
  t.settings = h.settings;
  t.values = ReadPolicyNumbers<double>(in, path, h, h.shape.actions, &line);
  return t;
}

}  // namespace planbench::learners
