#include "learners/common/lattice_driver.h"

#include "maps/lattice.h"
#include "method/errors.h"

namespace planbench::learners {

PolicyShape LatticeShape(const geometry::Problem& problem, const LatticeMdpOptions& options) {
  const maps::Lattice::Extent extent = maps::Lattice::ExtentOf(problem);
  return {extent.nx, extent.ny, options.headings, options.actions, options.step};
}

std::string CheckPolicyShape(const std::string& path, PolicyHeader (*read)(const std::string&),
                             const geometry::Problem& problem, const LatticeMdpOptions& options,
                             PolicyHeader* header_out) {
  if (path.empty()) return "";
  PolicyHeader header;
  try {
    header = read(path);
  } catch (const method::ConfigError& e) {
    return std::string("policy: ") + e.what();
  }
  if (header_out != nullptr) *header_out = header;
  const PolicyShape shape = LatticeShape(problem, options);
  if (header.shape == shape) return "";
  return "policy: " + path + " was saved for the lattice " + header.shape.ToString() +
         " but this scene's is " + shape.ToString() +
         " (load it with the settings it was trained with, on a scene of the same lattice)";
}

QNetworkFile NetworkPolicyFile::Describe(const std::string& scene, const PolicyShape& shape) const {
  QNetworkFile file;
  file.method = method_;
  file.scene = scene;
  file.shape = shape;
  file.network = agent_.network;
  for (const std::string& f : agent_.features) {
    file.features += (file.features.empty() ? "" : ",") + f;
  }
  return file;
}

void NetworkPolicyFile::Read(const std::string& path, const geometry::Problem& /*problem*/,
                             const PolicyShape& shape) {
  // The shape is checked with the layers and features, once the agent is made (Install).
  path_ = path;
  shape_ = shape;
  loaded_ = LoadQNetwork(path);
}

std::string NetworkPolicyFile::Install() {
  CheckQNetwork(path_, loaded_, Describe("", shape_));
  agent_.load(loaded_.parameters);
  return loaded_.scene;
}

void NetworkPolicyFile::Save(const std::string& path, const geometry::Problem& problem,
                             const PolicyShape& shape,
                             const std::map<std::string, std::string>& settings) {
  QNetworkFile file = Describe(problem.scene_name, shape);
  file.settings = settings;
  file.parameters = agent_.parameters();
  SaveQNetwork(path, file);
}

const Rollout& LatticeSolveParts::FinalRollout(const geometry::Problem& problem,
                                               const LatticeMdp& mdp,
                                               method::MethodResult* result) {
  const Rollout& rollout = agent_->GreedyRollout();
  AttachGreedyPath(problem, mdp, rollout, result);
  return rollout;
}

method::MethodResult SolveOnLattice(const geometry::Problem& problem, const method::Budget& budget,
                                    const LatticeSolveConfig& config, LatticeSolveParts& parts) {
  const auto t0 = Clock::now();
  method::MethodResult result;
  const LatticeLearnerOptions& lattice_options = config.lattice;
  if (RefuseSetupOverBudget(problem, lattice_options.mdp, budget, t0, &result)) return result;
  const LatticeMdp mdp(problem, lattice_options.mdp);
  if (OutOfTime("while the lattice MDP was built", budget, t0, &result)) return result;
  if (RefuseUnlearnable(problem, mdp, t0, &result)) return result;
  const maps::Lattice& lattice = mdp.lattice();
  const PolicyShape shape{lattice.nx(), lattice.ny(), mdp.headings(), mdp.num_actions(),
                          lattice.step()};
  const bool load = !config.policy.empty();
  // The file is read before the agent is made: hrl-ddpg's agent may train a controller first.
  if (load) parts.policy_file().Read(config.policy, problem, shape);
  LatticeAgent* agent = parts.MakeAgent(mdp, t0, &result);
  if (agent == nullptr) return result;
  const char* phase = parts.agent_phase();
  if (phase != nullptr && OutOfTime(phase, budget, t0, &result)) return result;
  result.extra["max_episode_steps"] = static_cast<double>(agent->max_episode_steps());
  parts.RecordSetup(t0, &result);

  bool converged = false;
  const bool given = !load && parts.given();
  if (load) {
    const std::string scene = parts.policy_file().Install();
    NoteLoadedPolicy(config.policy, scene, problem, &result);
    parts.AfterLoading(&result);
  } else if (given) {
    parts.AfterGiven(&result);
  } else {
    if (!parts.BeforeTraining(budget, t0, &result)) return result;
    converged = TrainUntilConverged(*agent, mdp, lattice_options.convergence, budget, t0, &result);
    parts.AfterTraining(&result);
  }

  const Rollout& rollout = parts.FinalRollout(problem, mdp, &result);
  if (!config.save.empty()) parts.policy_file().Save(config.save, problem, shape, config.settings);
  if (load) {
    FinishLoadedResult(rollout, t0, &result);
  } else if (given) {
    FinishLoadedResult(rollout, t0, &result, "the given policy's");
  } else {
    FinishTrainedResult(converged, rollout, t0, &result);
  }
  parts.Conclude(&result);
  return result;
}

}  // namespace planbench::learners
