#include "learners/dqn/q_network_file.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/errors.h"

namespace planbench::learners {
namespace {
constexpr const char* kFormat = "planbench-qnet/1";
constexpr int kPerLine = 8;
}  // namespace

void SaveQNetwork(const std::string& path, const QNetworkFile& file) {
  std::ofstream out(path);
  if (!out) throw geometry::ConfigError(path, 0, "cannot open the network file for writing");
  out << kFormat << "\n";
  out << "method " << file.method << "\n";
  out << "scene " << (file.scene.empty() ? "-" : file.scene) << "\n";
  const auto& s = file.shape;
  out << "shape " << s.nx << " " << s.ny << " " << s.headings << " " << s.actions << " " << s.step
      << "\n";
  out << "network " << file.network << "\n";
  out << "features " << file.features << "\n";
  for (const auto& [k, v] : file.settings) {
    if (k.find_first_of(" \n") == std::string::npos && v.find('\n') == std::string::npos) {
      out << "setting " << k << " " << v << "\n";
    }
  }
  out << "parameters " << file.parameters.size() << "\n";
  out.precision(std::numeric_limits<float>::max_digits10);
  for (size_t i = 0; i < file.parameters.size(); ++i) {
    out << file.parameters[i]
        << ((i + 1) % kPerLine == 0 || i + 1 == file.parameters.size() ? "\n" : " ");
  }
  out.flush();
  if (!out) throw geometry::ConfigError(path, 0, "cannot write the network file");
}

QNetworkFile LoadQNetwork(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw geometry::ConfigError(path, 0, "cannot open the network file");
  QNetworkFile f;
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
                                std::string("not a Q-network: the first line must be ") + kFormat);
  }
  bool have_shape = false;
  long count = -1;
  while (count < 0) {
    next_line("'parameters N'");
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "method") {
      ss >> f.method;
    } else if (key == "scene") {
      ss >> f.scene;
      if (f.scene == "-") f.scene.clear();
    } else if (key == "shape") {
      auto& s = f.shape;
      if (!(ss >> s.nx >> s.ny >> s.headings >> s.actions >> s.step) || s.nx <= 0 || s.ny <= 0 ||
          s.headings <= 0 || s.actions <= 0 || s.step <= 0) {
        throw geometry::ConfigError(
            path, line_no, "shape expects five positive integers: NX NY HEADINGS ACTIONS STEP");
      }
      have_shape = true;
    } else if (key == "network") {
      ss >> f.network;
    } else if (key == "features") {
      ss >> f.features;
    } else if (key == "setting") {
      std::string k, v;
      ss >> k;
      std::getline(ss, v);
      if (!v.empty() && v[0] == ' ') v.erase(0, 1);
      f.settings[k] = v;
    } else if (key == "parameters") {
      if (!have_shape || f.network.empty()) {
        throw geometry::ConfigError(path, line_no, "'parameters' before 'shape' and 'network'");
      }
      if (!(ss >> count) || count <= 0) {
        throw geometry::ConfigError(path, line_no, "parameters expects a positive count");
      }
    } else {
      throw geometry::ConfigError(path, line_no, "unknown key '" + key + "'");
    }
  }
  f.parameters.reserve(count);
  while (static_cast<long>(f.parameters.size()) < count) {
    next_line("more parameters");
    std::istringstream ss(line);
    float v;
    while (ss >> v) {
      if (!std::isfinite(v)) throw geometry::ConfigError(path, line_no, "a value is not finite");
      f.parameters.push_back(v);
    }
    if (!ss.eof() || static_cast<long>(f.parameters.size()) > count) {
      throw geometry::ConfigError(path, line_no, "malformed parameter line");
    }
  }
  return f;
}

QNetworkFile LoadQNetwork(const std::string& path, const QNetworkFile& expected) {
  QNetworkFile f = LoadQNetwork(path);
  auto refuse = [&](const std::string& what, const std::string& has, const std::string& needs) {
    throw geometry::ConfigError(path, 0,
                                "the network has " + what + " " + has + " but this run needs " +
                                    needs +
                                    " (load it with the settings it was trained with, on a scene "
                                    "of the same lattice)");
  };
  if (f.shape != expected.shape) refuse("shape", f.shape.ToString(), expected.shape.ToString());
  if (f.network != expected.network) refuse("layers", f.network, expected.network);
  if (f.features != expected.features) refuse("features", f.features, expected.features);
  return f;
}

}  // namespace planbench::learners
