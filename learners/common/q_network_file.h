#pragma once
/// A trained Q-network and its file format (`planbench-qnet/1`, text, the policy file layout of
/// learners/common/policy_file.h), so that a trained agent can be saved and replayed without
/// training, as the paper does with its networks:
///
///   planbench-qnet/1
///   method dqn
///   scene P1
///   shape NX NY HEADINGS ACTIONS STEP      (the lattice MDP, as a Q-table's shape)
///   network 19-64-64-4                     (inputs, hidden widths, outputs)
///   features x,y,heading0,...,clearance    (the input rows, in order)
///   setting KEY VALUE                      (any number: the parameters it was trained with)
///   parameters N
///   N values, eight a line, each float written exactly
///
/// The shape, the network and the features are what make a network usable by a run: a file
/// that differs in any of them is refused, naming both.

#include <map>
#include <string>
#include <vector>

#include "learners/common/policy_file.h"

namespace planbench::learners {

/// The header of the network file at `path` (what the network learners' Validate checks of
/// `policy`); reads the numbers too, and throws method::ConfigError(path, line, ...) on a missing
/// file or a malformed header or body.
PolicyHeader ReadQNetworkHeader(const std::string& path);

/// A saved network with what it was trained on.
struct QNetworkFile {
  std::string method;
  std::string scene;
  PolicyShape shape;
  std::string network;   ///< nn::MlpShape::ToString()
  std::string features;  ///< the feature names joined by ','
  std::map<std::string, std::string> settings;
  std::vector<float> parameters;  ///< nn::Mlp's flat layout
};

/// Writes the file; throws method::ConfigError(path, 0, ...) when it cannot be written.
void SaveQNetwork(const std::string& path, const QNetworkFile& file);

/// Reads a file; throws method::ConfigError(path, line, ...) on a missing or malformed file.
QNetworkFile LoadQNetwork(const std::string& path);

/// Reads a file and checks its shape, network and features against `expected`'s; a mismatch
/// throws method::ConfigError naming both.
QNetworkFile LoadQNetwork(const std::string& path, const QNetworkFile& expected);
/// The check of LoadQNetwork(path, expected) on the file `f` read from `path`.
void CheckQNetwork(const std::string& path, const QNetworkFile& f, const QNetworkFile& expected);

}  // namespace planbench::learners
