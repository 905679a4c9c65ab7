#pragma once
/// The policy file of `ddpg` (`save=FILE` / `policy=FILE`, planbench plan --save/--policy):
/// text, `planbench-ddpg/1`, with the observation layout, the networks' shapes, the settings
/// it was trained with and the float parameters of the actor and the critics (printed with 9
/// significant digits, which read back as the same float).

#include <map>
#include <string>
#include <vector>

#include "method/params.h"

namespace planbench::learners {

/// What a policy file holds.
struct DdpgFile {
  std::string method = "ddpg";
  std::string scene;
  std::string observation;  ///< DriveEnv::ObservationLayout()
  std::string actor;        ///< MlpShape::ToString(), e.g. 23-64-64-2
  std::string critic;       ///< e.g. 25-64-64-1
  int critics = 1;          ///< 2 with twin critics
  std::map<std::string, std::string> settings;
  std::vector<float> actor_parameters, critic1_parameters, critic2_parameters;
};

/// Writes `file` to `path`; throws method::SystemError when it cannot be written.
void SaveDdpgFile(const std::string& path, const DdpgFile& file);

/// Reads `path` and checks it against `expected` (its observation, actor, critic and critics;
/// the parameters' counts follow from the shapes and are checked before anything is
/// allocated). Throws method::ConfigError (path:line) on a malformed file or one made for
/// another layout, naming both. With `header_only`, stops after the checks of the header.
DdpgFile LoadDdpgFile(const std::string& path, const DdpgFile& expected, bool header_only = false);

}  // namespace planbench::learners
