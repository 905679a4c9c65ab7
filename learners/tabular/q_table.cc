#include "learners/tabular/q_table.h"

#include <fstream>

#include "learners/common/policy_file.h"
#include "method/errors.h"

namespace planbench::learners {
namespace {

const PolicyFormat& QTableFormat() {
  static const PolicyFormat kFormat{"planbench-qtable/1", "Q-table", "values", {}, {}};
  return kFormat;
}

}  // namespace

PolicyHeader ReadQTableHeader(const std::string& path) {
  // The whole file, not the header alone: a damaged number or a row too many is then refused by
  // Validate(), before any run, rather than by Solve().
  std::ifstream in;
  int line = 0;
  const PolicyHeader h = RequireTableSize(path, OpenPolicyFile(path, QTableFormat(), &in, &line));
  ReadPolicyNumbers<double>(in, path, h, h.shape.actions, &line);
  return h;
}

void SaveQTable(const std::string& path, const QTableFile& table) {
  PolicyHeader h;
  h.method = table.method;
  h.scene = table.scene;
  h.shape = table.shape;
  h.settings = table.settings;
  WritePolicyFile(path, QTableFormat(), h, table.values, table.shape.actions);
}

QTableFile LoadQTable(const std::string& path) {
  std::ifstream in;
  int line = 0;
  const PolicyHeader h = RequireTableSize(path, OpenPolicyFile(path, QTableFormat(), &in, &line));
  QTableFile t;
  t.method = h.method;
  t.scene = h.scene;
  t.shape = h.shape;
  t.settings = h.settings;
  t.values = ReadPolicyNumbers<double>(in, path, h, h.shape.actions, &line);
  return t;
}

QTableFile LoadQTable(const std::string& path, const PolicyShape& expected,
                      const std::string& method) {
  QTableFile t = LoadQTable(path);
  PolicyHeader h;
  h.method = t.method;
  h.shape = t.shape;
  CheckPolicyMethod(path, h, method);
  if (t.shape != expected) {
    throw method::ConfigError(path, 0,
                              "the Q-table has shape " + t.shape.ToString() +
                                  " but this run needs " + expected.ToString() +
                                  " (load it with the actions, step and headings it was trained "
                                  "with, on a scene of the same lattice)");
  }
  return t;
}

}  // namespace planbench::learners
