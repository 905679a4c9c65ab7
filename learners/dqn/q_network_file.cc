#include "learners/dqn/q_network_file.h"

#include <fstream>

#include "geometry/errors.h"

namespace planbench::learners {
namespace {

constexpr int kPerLine = 8;

const PolicyFormat& QNetworkFormat() {
  static const PolicyFormat kFormat{
      "planbench-qnet/1", "Q-network", "parameters", {"network", "features"}, {"network"}};
  return kFormat;
}

}  // namespace

PolicyHeader ReadQNetworkHeader(const std::string& path) {
  return ReadPolicyHeader(path, QNetworkFormat());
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
  PolicyHeader h = OpenPolicyFile(path, QNetworkFormat(), &in, &line);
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
