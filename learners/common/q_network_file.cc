#include "learners/common/q_network_file.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include "method/errors.h"

namespace planbench::learners {
namespace {

constexpr int kPerLine = 8;

const PolicyFormat& QNetworkFormat() {
  static const PolicyFormat kFormat{
      "planbench-qnet/1", "Q-network", "parameters", {"network", "features"}, {"network"}};
  return kFormat;
}

// The network's parameter count from its layers ("19-64-64-4": weights and biases of each
// layer), or -1 when the text is not such a list of widths in [1, 4096] (2 to 16 of them).
long NetworkParameters(const std::string& network) {
  // Several networks in one file (a3c's actor and critic) are joined by '+'.
  const size_t plus = network.find('+');
  if (plus != std::string::npos) {
    const long a = NetworkParameters(network.substr(0, plus));
    const long b = NetworkParameters(network.substr(plus + 1));
    return a < 0 || b < 0 ? -1 : a + b;
  }
  std::vector<long> widths;
  size_t at = 0;
  while (at <= network.size()) {
    const size_t dash = std::min(network.find('-', at), network.size());
    const std::string w = network.substr(at, dash - at);
    if (w.empty() || w.size() > 4 || w.find_first_not_of("0123456789") != std::string::npos)
      return -1;
    widths.push_back(std::stol(w));
    if (widths.back() < 1 || widths.back() > 4096) return -1;
    at = dash + 1;
  }
  if (widths.size() < 2 || widths.size() > 16) return -1;
  long n = 0;
  for (size_t i = 0; i + 1 < widths.size(); ++i) n += (widths[i] + 1) * widths[i + 1];
  return n;
}

// The header, its count checked against its layers.
PolicyHeader CheckedHeader(const std::string& path, PolicyHeader h) {
  const std::string& network = h.keys["network"];
  const long n = NetworkParameters(network);
  if (n < 0) {
    throw method::ConfigError(path, h.count_line,
                              "network '" + network +
                                  "' must be 2 to 16 layer widths in [1, 4096] joined by '-' "
                                  "(several networks joined by '+')");
  }
  if (h.count != n) {
    throw method::ConfigError(path, h.count_line,
                              "parameters " + std::to_string(h.count) + " but network " + network +
                                  " has " + std::to_string(n));
  }
  return h;
}

}  // namespace

PolicyHeader ReadQNetworkHeader(const std::string& path) {
  // The whole file, so that Validate() refuses damaged numbers before any run.
  std::ifstream in;
  int line = 0;
  const PolicyHeader h = CheckedHeader(path, OpenPolicyFile(path, QNetworkFormat(), &in, &line));
  ReadPolicyNumbers<float>(in, path, h, 0, &line);
  return h;
}

void SaveQNetwork(const std::string& path, const QNetworkFile& file) {
  PolicyHeader h;
  h.method = file.method;
  h.scene = file.scene;
  h.shape = file.shape;
  h.keys = {{"network", file.network}, {"features", file.features}};
  h.settings = file.settings;
  WritePolicyFile(path, QNetworkFormat(), h, file.parameters, kPerLine);
}

QNetworkFile LoadQNetwork(const std::string& path) {
  std::ifstream in;
  int line = 0;
  PolicyHeader h = CheckedHeader(path, OpenPolicyFile(path, QNetworkFormat(), &in, &line));
  QNetworkFile f;
  f.method = h.method;
  f.scene = h.scene;
  f.shape = h.shape;
  f.network = h.keys["network"];
  f.features = h.keys["features"];
  f.settings = h.settings;
  f.parameters = ReadPolicyNumbers<float>(in, path, h, 0, &line);
  return f;
}

QNetworkFile LoadQNetwork(const std::string& path, const QNetworkFile& expected) {
  QNetworkFile f = LoadQNetwork(path);
  CheckQNetwork(path, f, expected);
  return f;
}

void CheckQNetwork(const std::string& path, const QNetworkFile& f, const QNetworkFile& expected) {
  PolicyHeader h;
  h.method = f.method;
  h.shape = f.shape;
  CheckPolicyMethod(path, h, expected.method);
  auto refuse = [&](const std::string& what, const std::string& has, const std::string& needs) {
    throw method::ConfigError(path, 0,
                              "the network has " + what + " " + has + " but this run needs " +
                                  needs +
                                  " (load it with the settings it was trained with, on a scene "
                                  "of the same lattice)");
  };
  if (f.shape != expected.shape) refuse("shape", f.shape.ToString(), expected.shape.ToString());
  if (f.network != expected.network) refuse("layers", f.network, expected.network);
  if (f.features != expected.features) refuse("features", f.features, expected.features);
}

}  // namespace planbench::learners
