#include "learners/tabular/q_table.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/errors.h"

namespace planbench::learners {
namespace {
constexpr const char* kFormat = "planbench-qtable/1";
}

std::string QTableShape::ToString() const {
  std::ostringstream ss;
  ss << "nx=" << nx << " ny=" << ny << " headings=" << headings << " actions=" << actions
     << " step=" << step;
  return ss.str();
}

void SaveQTable(const std::string& path, const QTableFile& table) {
  std::ofstream out(path);
  if (!out) throw geometry::ConfigError(path, 0, "cannot open the Q-table file for writing");
  out << kFormat << "\n";
  out << "method " << table.method << "\n";
  out << "scene " << (table.scene.empty() ? "-" : table.scene) << "\n";
  const auto& s = table.shape;
  out << "shape " << s.nx << " " << s.ny << " " << s.headings << " " << s.actions << " " << s.step
      << "\n";
  for (const auto& [k, v] : table.settings) {
    if (k.find_first_of(" \n") == std::string::npos && v.find('\n') == std::string::npos) {
      out << "setting " << k << " " << v << "\n";
    }
  }
  out << "values " << table.values.size() << "\n";
  out.precision(std::numeric_limits<double>::max_digits10);
  for (size_t i = 0; i < table.values.size(); ++i) {
    out << table.values[i] << ((i + 1) % s.actions == 0 ? "\n" : " ");
  }
  out.flush();
  if (!out) throw geometry::ConfigError(path, 0, "cannot write the Q-table file");
}

QTableFile LoadQTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw geometry::ConfigError(path, 0, "cannot open the Q-table file");
  QTableFile t;
  std::string line;
  int line_no = 0;
  auto next_line = [&](const char* what) {
    if (!std::getline(in, line)) {
      throw geometry::ConfigError(path, line_no,
                                  std::string("unexpected end of file, expected ") + what);
    }
    ++line_no;
  };
  next_line(kFormat);
  if (line != kFormat) {
    throw geometry::ConfigError(path, line_no,
                                std::string("not a Q-table: the first line must be ") + kFormat);
  }
  bool have_shape = false;
  long count = -1;
  while (count < 0) {
    next_line("'values N'");
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "method") {
      ss >> t.method;
    } else if (key == "scene") {
      ss >> t.scene;
      if (t.scene == "-") t.scene.clear();
    } else if (key == "shape") {
      auto& s = t.shape;
      if (!(ss >> s.nx >> s.ny >> s.headings >> s.actions >> s.step) || s.nx <= 0 || s.ny <= 0 ||
          s.headings <= 0 || s.actions <= 0 || s.step <= 0) {
        throw geometry::ConfigError(
            path, line_no, "shape expects five positive integers: NX NY HEADINGS ACTIONS STEP");
      }
      have_shape = true;
    } else if (key == "setting") {
      std::string k, v;
      ss >> k;
      std::getline(ss, v);
      if (!v.empty() && v[0] == ' ') v.erase(0, 1);
      t.settings[k] = v;
    } else if (key == "values") {
      if (!have_shape) throw geometry::ConfigError(path, line_no, "'values' before 'shape'");
      if (!(ss >> count) || count != t.shape.size()) {
        throw geometry::ConfigError(path, line_no,
                                    "values expects the table size " +
                                        std::to_string(t.shape.size()) + " (" + t.shape.ToString() +
                                        ")");
      }
    } else {
      throw geometry::ConfigError(path, line_no, "unknown key '" + key + "'");
    }
  }
  t.values.reserve(count);
  while (static_cast<long>(t.values.size()) < count) {
    next_line("more values");
    std::istringstream ss(line);
    double v;
    int in_row = 0;
    while (ss >> v) {
      if (!std::isfinite(v)) throw geometry::ConfigError(path, line_no, "a value is not finite");
      t.values.push_back(v);
      ++in_row;
    }
    if (!ss.eof() || in_row != t.shape.actions) {
      throw geometry::ConfigError(
          path, line_no, "expected " + std::to_string(t.shape.actions) + " numbers a line");
    }
  }
  return t;
}

QTableFile LoadQTable(const std::string& path, const QTableShape& expected) {
  QTableFile t = LoadQTable(path);
  if (t.shape != expected) {
    throw geometry::ConfigError(path, 0,
                                "the Q-table has shape " + t.shape.ToString() +
                                    " but this run needs " + expected.ToString() +
                                    " (load it with the actions, step and headings it was trained "
                                    "with, on a scene of the same lattice)");
  }
  return t;
}

}  // namespace planbench::learners
