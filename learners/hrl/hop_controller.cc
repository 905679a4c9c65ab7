#include "learners/hrl/hop_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "geometry/world.h"
#include "learners/common/continuous_log.h"
#include "learners/common/exploration.h"
#include "maps/lattice.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "method/params.h"

namespace planbench::learners {

// Defined in the file that cmake/embed_controller.cmake generates at build time.
const char* EmbeddedHopController();

namespace {

using geometry::Pose2;
using geometry::Vec2;
using Matrix = nn::MatrixT<float>;

// The 8 compass directions of the lattice, in lattice units.
constexpr int kCompass[8][2] = {{1, 0},  {1, 1},   {0, 1},  {-1, 1},
                                {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

// Draws hops in one problem's free space: its valid lattice points, found once.
class HopSampler {
 public:
  HopSampler(const geometry::Problem& problem, const HopTrainingOptions& options)
      : problem_(problem), options_(options) {
    const maps::Lattice lattice(problem, maps::LatticeOptions{1});
    for (int c = 0; c < lattice.num_cells(); ++c) {
      if (!lattice.IsState(c)) continue;
      points_.push_back(lattice.Point(c));
      // The disc touches the bounds there (valid by the contract): the paper's starts are such
      // points, and any arc that curves toward the wall collides at once.
      if (problem.world->Clearance(lattice.Point(c)) <= 1e-9) {
        wall_points_.push_back(lattice.Point(c));
      }
    }
  }

  // One hop, or false after 100 draws that found none.
  bool Draw(Rng& rng, HopTask* hop) const {
    if (points_.empty()) return false;
    const geometry::World& world = *problem_.world;
    const double spacing = problem_.lattice_spacing;
    for (int attempt = 0; attempt < 100; ++attempt) {
      // Most hops start where the last one arrived: anywhere within the tolerance of a lattice
      // point, with any heading. A fifth start exactly on a lattice point whose disc touches
      // the bounds, another fifth exactly on any lattice point, both with one of the 8 compass
      // headings: the first hop of an episode starts at the scene's start, and the paper's
      // starts are such poses, heading along a wall.
      const double kind = Uniform01(rng);
      const bool on_wall = kind < 0.4 && !wall_points_.empty();
      const std::vector<Vec2>& pool = on_wall ? wall_points_ : points_;
      const Vec2 p = pool[UniformInt(rng, static_cast<int>(pool.size()))];
      Pose2 from{p.x, p.y, geometry::kPi / 4 * (UniformInt(rng, 8) - 3)};
      if (kind >= 0.5) {
        const double r = options_.tolerance * std::sqrt(Uniform01(rng));
        const double a = 2.0 * geometry::kPi * Uniform01(rng);
        from = {p.x + r * std::cos(a), p.y + r * std::sin(a),
                geometry::kPi * (2.0 * Uniform01(rng) - 1.0)};
      }
      const int k =
          options_.hop_spacings[UniformInt(rng, static_cast<int>(options_.hop_spacings.size()))];
      const int* d = kCompass[UniformInt(rng, 8)];
      const Pose2 to{p.x + k * spacing * d[0], p.y + k * spacing * d[1], from.theta};
      if (!world.IsValid(from) || !world.IsValid(to) || !world.IsMotionValid(from, to)) continue;
      hop->from = from;
      hop->waypoint = to.position();
      hop->max_steps =
          HopMaxSteps(options_, problem_.robot, geometry::Distance(from.position(), hop->waypoint));
      return true;
    }
    return false;
  }

 private:
  const geometry::Problem& problem_;
  const HopTrainingOptions& options_;
  std::vector<Vec2> points_, wall_points_;
};

// A generated scene with its world and problem, at a stable address (DriveEnv refers to it).
struct GeneratedProblem {
  GeneratedProblem(uint64_t seed, const maps::RandomSceneOptions& options)
      : scene(maps::GenerateRandomScene(seed, options)),
        problem(scene.MakeProblem(scene.BuildWorld())) {}
  maps::Scene scene;
  geometry::Problem problem;
};

std::string JoinSeeds(const std::vector<uint64_t>& seeds, const char* sep) {
  std::string s;
  for (const uint64_t v : seeds) s += (s.empty() ? "" : sep) + std::to_string(v);
  return s;
}

nn::MlpShape ActorShape(const DriveEnvOptions& env, const std::vector<int>& hidden) {
  return {env.ObservationSize(), hidden, 2};
}

// The controller file's text: "key value" lines, then the actor's parameters.
void WriteController(std::ostream& out, const HopControllerFile& f) {
  out << kHopControllerFormat << "\n";
  out << "observation " << f.observation << "\n";
  out << "actor " << f.actor << "\n";
  out << "dt " << method::FormatNumber(f.dt) << "\n";
  out << "rays " << f.rays << "\n";
  out << "ray_range " << method::FormatNumber(f.ray_range) << "\n";
  out << "hop_scale " << method::FormatNumber(f.hop_scale) << "\n";
  out << "tolerance " << method::FormatNumber(f.tolerance) << "\n";
  // A controller of given scenes names them; one of generated scenes gives their seeds (and its
  // file is what it was before train_scenes existed).
  if (f.train_scenes.empty()) {
    out << "train_scene_seeds " << JoinSeeds(f.train_scene_seeds, " ") << "\n";
  } else {
    out << "train_scenes " << f.train_scenes << "\n";
  }
  out << "held_out_scene_seeds " << JoinSeeds(f.held_out_scene_seeds, " ") << "\n";
  out << "train_s " << method::FormatNumber(f.train_s) << "\n";
  out << "episodes " << f.episodes << "\n";
  out << "held_out_success " << method::FormatNumber(f.held_out_success) << "\n";
  out << "held_out_hops " << f.held_out_hops << "\n";
  out << "actor_parameters " << f.actor_parameters.size() << "\n";
  char buf[32];
  for (size_t i = 0; i < f.actor_parameters.size(); ++i) {
    // 9 significant digits read back as the same float.
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f.actor_parameters[i]));
    out << buf << ((i + 1) % 8 == 0 || i + 1 == f.actor_parameters.size() ? "\n" : " ");
  }
}

// Parses a controller file (`name` for the errors) and checks its layout and shape against
// the default options'.
HopControllerFile ParseController(std::istream& in, const std::string& name) {
  const HopTrainingOptions defaults;
  const DriveEnvOptions env = defaults.EnvOptions();
  const std::string want_observation = env.ObservationLayout();
  const nn::MlpShape want_shape = ActorShape(env, defaults.ddpg.hidden);
  HopControllerFile f;
  int line_no = 0;
  std::string line;
  auto fail = [&](const std::string& what) { throw method::ConfigError(name, line_no, what); };
  if (!std::getline(in, line)) fail("empty hop controller file");
  ++line_no;
  if (line != kHopControllerFormat) {
    fail("not a " + std::string(kHopControllerFormat) + " file (first line '" + line.substr(0, 40) +
         "')");
  }
  std::map<std::string, std::string> header;
  auto number = [&](const std::string& key) {
    const auto it = header.find(key);
    if (it == header.end()) fail("no '" + key + "' before actor_parameters");
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v)) {
      fail(key + " is not a number: '" + it->second + "'");
    }
    return v;
  };
  auto seeds = [&](const std::string& key) {
    std::vector<uint64_t> out;
    std::istringstream ss(header[key]);
    unsigned long long v;
    while (ss >> v) out.push_back(v);
    return out;
  };
  while (true) {
    if (!std::getline(in, line)) fail("unexpected end of file before actor_parameters");
    ++line_no;
    const size_t sp = line.find(' ');
    const std::string key = line.substr(0, sp);
    const std::string value = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (!header.emplace(key, value).second) fail("'" + key + "' given twice");
    if (key == "observation" && value != want_observation) {
      fail("the controller was trained on observations '" + value + "', this build's is '" +
           want_observation + "'");
    }
    if (key == "actor" && value != want_shape.ToString()) {
      fail("the controller's actor is " + value + ", this build's is " + want_shape.ToString());
    }
    if (key == "actor_parameters") break;
  }
  for (const char* key : {"observation", "actor"}) {
    if (!header.count(key)) fail(std::string("no '") + key + "' before actor_parameters");
  }
  f.observation = header["observation"];
  f.actor = header["actor"];
  f.dt = number("dt");
  f.rays = static_cast<int>(number("rays"));
  f.ray_range = number("ray_range");
  f.hop_scale = number("hop_scale");
  f.tolerance = number("tolerance");
  f.train_s = number("train_s");
  f.episodes = static_cast<long>(number("episodes"));
  f.held_out_success = number("held_out_success");
  f.held_out_hops = static_cast<int>(number("held_out_hops"));
  f.train_scene_seeds = seeds("train_scene_seeds");
  if (header.count("train_scenes")) f.train_scenes = header["train_scenes"];
  f.held_out_scene_seeds = seeds("held_out_scene_seeds");
  if (!(f.dt > 0)) fail("dt must be > 0");
  const long count = static_cast<long>(number("actor_parameters"));
  if (count != want_shape.num_parameters()) {
    fail("actor_parameters says " + header["actor_parameters"] + " values, the actor " + f.actor +
         " has " + std::to_string(want_shape.num_parameters()));
  }
  f.actor_parameters.reserve(count);
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ss(line);
    double x;
    while (ss >> x) f.actor_parameters.push_back(static_cast<float>(x));
    if (!ss.eof()) fail("not a number in actor_parameters");
    if (static_cast<long>(f.actor_parameters.size()) > count) fail("too many actor_parameters");
  }
  if (static_cast<long>(f.actor_parameters.size()) != count) {
    fail("unexpected end of file: " + std::to_string(f.actor_parameters.size()) + " of " +
         std::to_string(count) + " actor_parameters");
  }
  return f;
}

// The fraction of `hops` (in `problems`, by index) that `controller` arrives at.
double SuccessRate(const WaypointController& controller,
                   const std::vector<std::pair<const geometry::Problem*, HopTask>>& hops,
                   double tolerance) {
  if (hops.empty()) return 0.0;
  long arrived = 0;
  for (const auto& [problem, hop] : hops) {
    arrived += controller.Drive(*problem, hop.from, hop.waypoint, tolerance, hop.max_steps, nullptr)
                   .outcome == HopOutcome::kArrived;
  }
  return static_cast<double>(arrived) / static_cast<double>(hops.size());
}

// The fixed held-out hops: per_scene of each of options.held_out_scene_seeds' generated scenes
// (kept in `scenes`), options.held_out_hops in all. They are fixed by the held-out scenes'
// seeds alone, so that every training seed is judged on the same hops.
std::vector<std::pair<const geometry::Problem*, HopTask>> HeldOutHops(
    const HopTrainingOptions& options, std::vector<std::unique_ptr<GeneratedProblem>>* scenes) {
  std::vector<std::pair<const geometry::Problem*, HopTask>> hops;
  const int per_scene =
      (options.held_out_hops + static_cast<int>(options.held_out_scene_seeds.size()) - 1) /
      static_cast<int>(options.held_out_scene_seeds.size());
  for (const uint64_t s : options.held_out_scene_seeds) {
    scenes->push_back(std::make_unique<GeneratedProblem>(s, options.scenes));
    for (const HopTask& hop : SampleHops(scenes->back()->problem, options, per_scene, s)) {
      if (static_cast<int>(hops.size()) < options.held_out_hops) {
        hops.emplace_back(&scenes->back()->problem, hop);
      }
    }
  }
  return hops;
}

// The header of the file a training with `options` on the scenes `names` writes.
HopControllerFile NewControllerFile(const HopTrainingOptions& options, const std::string& names,
                                    int held_out_hops) {
  const DriveEnvOptions env_options = options.EnvOptions();
  HopControllerFile file;
  file.observation = env_options.ObservationLayout();
  file.actor = ActorShape(env_options, options.ddpg.hidden).ToString();
  file.dt = env_options.dt;
  file.rays = env_options.rays;
  file.ray_range = env_options.ray_range;
  file.hop_scale = options.hop_scale;
  file.tolerance = options.tolerance;
  file.train_scenes = names;
  file.held_out_scene_seeds = options.held_out_scene_seeds;
  file.held_out_hops = held_out_hops;
  return file;
}

}  // namespace

DdpgOptions HopAgentDefaults() {
  DdpgOptions o;
  // Every hop starts from rest, so ddpg's jitter cost of 0.5 would charge each hop a whole
  // goal's worth of reward for starting at all; a little still keeps the wheels steady.
  o.env.action_change_cost = 0.1;
  o.env.distance = DistanceKind::kEuclidean;
  o.warmup_steps = 500;
  return o;
}

maps::RandomSceneOptions HopTrainingScenes() {
  maps::RandomSceneOptions o;
  o.num_boxes = 14;
  o.num_circles = 8;
  return o;
}

std::string HopTrainingOptions::Validate() const {
  if (const std::string bad = ddpg.Validate(); !bad.empty()) return bad;
  if (ddpg.env.field_use != DriveFieldUse::kOff) {
    return "potential_field must be off: the field is a scene goal's, a hop has its own goal";
  }
  if (const std::string bad = scenes.Validate(); !bad.empty()) return "scenes: " + bad;
  if (train_scene_seeds.empty()) return "train_scene_seeds must not be empty";
  if (held_out_scene_seeds.empty()) return "held_out_scene_seeds must not be empty";
  for (const uint64_t s : held_out_scene_seeds) {
    if (std::find(train_scene_seeds.begin(), train_scene_seeds.end(), s) !=
        train_scene_seeds.end()) {
      return "held-out scene seed " + std::to_string(s) + " is also a training seed";
    }
  }
  if (hop_spacings.empty()) return "hop_spacings must not be empty";
  for (const int k : hop_spacings) {
    if (k < 1 || k > 10) return "hop_spacings must be in 1..10";
  }
  if (!(hop_scale > 0 && std::isfinite(hop_scale))) return "hop_scale must be > 0";
  if (!(tolerance > 0 && std::isfinite(tolerance))) return "tolerance must be > 0";
  if (!(max_steps_factor >= 1 && std::isfinite(max_steps_factor))) {
    return "max_steps_factor must be >= 1";
  }
  if (max_steps_slack < 0) return "max_steps_slack must be >= 0";
  if (held_out_hops < 1) return "held_out_hops must be >= 1";
  if (eval_interval < 1) return "eval_interval must be >= 1";
  if (eval_interval > std::numeric_limits<int>::max()) {
    return "eval_interval must be <= " + std::to_string(std::numeric_limits<int>::max());
  }
  if (!(success_threshold > 0 && success_threshold <= 1)) {
    return "success_threshold must be in (0, 1]";
  }
  if (max_episodes < 1) return "max_episodes must be >= 1";
  return "";
}

DriveEnvOptions HopTrainingOptions::EnvOptions() const {
  DriveEnvOptions env = ddpg.env;
  env.distance = DistanceKind::kEuclidean;
  env.distance_scale = hop_scale;
  return env;
}

long HopMaxSteps(const HopTrainingOptions& options, const geometry::Robot& robot, double length) {
  const double full_speed_step = robot.max_wheel_speed * options.ddpg.env.dt;
  return static_cast<long>(std::ceil(options.max_steps_factor * length / full_speed_step)) +
         options.max_steps_slack;
}

std::vector<HopTask> SampleHops(const geometry::Problem& problem, const HopTrainingOptions& options,
                                int count, uint64_t seed) {
  const HopSampler sampler(problem, options);
  Rng rng(seed);
  std::vector<HopTask> hops;
  HopTask hop;
  while (static_cast<int>(hops.size()) < count && sampler.Draw(rng, &hop)) hops.push_back(hop);
  return hops;
}

DdpgWaypointController::DdpgWaypointController(HopControllerFile file, std::string source)
    : file_(std::move(file)), source_(std::move(source)), actor_(nn::MlpShape{1, {}, 1}) {
  HopTrainingOptions defaults;
  env_ = defaults.EnvOptions();
  env_.dt = file_.dt;
  env_.rays = file_.rays;
  env_.ray_range = file_.ray_range;
  env_.distance_scale = file_.hop_scale;
  env_.max_episode_steps = 1;  // each Drive sets its own limit
  // The actor's shape from the file's "a-b-...-z".
  std::vector<int> sizes;
  std::string text = file_.actor;
  std::replace(text.begin(), text.end(), '-', ',');
  if (!nn::ParseLayers(text, &sizes) || sizes.size() < 2) {
    throw std::invalid_argument("hop controller: bad actor shape '" + file_.actor + "'");
  }
  const nn::MlpShape shape{sizes.front(), {sizes.begin() + 1, sizes.end() - 1}, sizes.back()};
  if (shape.inputs != env_.ObservationSize() || shape.outputs != 2 ||
      static_cast<long>(file_.actor_parameters.size()) != shape.num_parameters()) {
    throw std::invalid_argument("hop controller: actor " + file_.actor + " does not fit " +
                                std::to_string(file_.actor_parameters.size()) + " parameters and " +
                                std::to_string(env_.rays) + " rays");
  }
  actor_ = nn::Mlp<float>(shape);
  actor_.parameters() = Eigen::Map<const nn::VectorT<float>>(
      file_.actor_parameters.data(), static_cast<Eigen::Index>(shape.num_parameters()));
}

HopResult DdpgWaypointController::Drive(const geometry::Problem& problem, const Pose2& from,
                                        const Vec2& waypoint, double tolerance, long max_steps,
                                        geometry::Path* trace) const {
  HopResult r;
  r.end = from;
  if (geometry::Distance(from.position(), waypoint) <= tolerance) {
    r.outcome = HopOutcome::kArrived;
    return r;
  }
  if (max_steps < 1) return r;  // kTimeout, nothing driven
  // Everything of this call lives here: the controller itself is only read.
  DriveEnv env(problem, env_);
  env.SetEpisode(from, waypoint, tolerance, max_steps);
  std::vector<float> obs(env.observation_size());
  while (true) {
    env.Observe(obs.data());
    const Matrix y = actor_.Evaluate(
        Eigen::Map<const Matrix>(obs.data(), static_cast<Eigen::Index>(obs.size()), 1));
    const double action[2] = {std::tanh(static_cast<double>(y(0, 0))),
                              std::tanh(static_cast<double>(y(1, 0)))};
    const DriveStep step = env.Step(action, trace);
    if (step.outcome == DriveOutcome::kCollision) {
      r.outcome = HopOutcome::kCollision;
      break;
    }
    ++r.steps;
    r.length += step.length;
    r.turning += step.turning;
    if (step.outcome == DriveOutcome::kGoal) {
      r.outcome = HopOutcome::kArrived;
      break;
    }
    if (step.outcome == DriveOutcome::kTimeLimit) break;  // kTimeout
  }
  r.end = env.pose();
  return r;
}

std::string DdpgWaypointController::Describe() const {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f%%", 100.0 * file_.held_out_success);
  return "ddpg hop controller from " + source_ + ", trained " +
         method::FormatNumber(std::round(file_.train_s * 10) / 10) + " s (" +
         std::to_string(file_.episodes) + " hops) on " +
         (file_.train_scenes.empty() ? "generated scenes " + JoinSeeds(file_.train_scene_seeds, ",")
                                     : "scenes " + file_.train_scenes) +
         ", held-out success " + rate + " of " + std::to_string(file_.held_out_hops) + " hops";
}

void DdpgWaypointController::Save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw method::SystemError("cannot write the hop controller file " + path);
  WriteController(out, file_);
  out.flush();
  if (!out) throw method::SystemError("cannot write the hop controller file " + path);
}

std::unique_ptr<DdpgWaypointController> LoadHopController(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw method::ConfigError(file, 0, "cannot read the hop controller file");
  return std::make_unique<DdpgWaypointController>(ParseController(in, file), file);
}

std::unique_ptr<DdpgWaypointController> BuiltinHopController() {
  static const std::string name = "builtin:experiments/controllers/hrl-ddpg.controller";
  // Parsed once (a few milliseconds of text to floats), however many runs ask for it; a
  // function-local static is initialised once even when threads race for it.
  static const HopControllerFile file = [] {
    const std::string text = EmbeddedHopController();
    if (text.empty()) {
      throw method::ConfigError(name, 0,
                                "no hop controller was embedded at build time: make one with "
                                "`planbench train-controller --out "
                                "experiments/controllers/hrl-ddpg.controller` and rebuild");
    }
    std::istringstream in(text);
    return ParseController(in, name);
  }();
  return std::make_unique<DdpgWaypointController>(file, name);
}

HopTrainingResult TrainHopController(const std::vector<const geometry::Problem*>& problems,
                                     const HopTrainingOptions& options, uint64_t seed,
                                     Clock::time_point deadline, const std::string& save_path) {
  if (const std::string bad = options.Validate(); !bad.empty()) {
    throw method::ConfigError("", 0, "hop controller training: " + bad);
  }
  if (problems.empty()) {
    throw method::ConfigError("", 0, "hop controller training: no problems to train on");
  }
  const auto t0 = Clock::now();
  HopTrainingResult result;
  const DriveEnvOptions env_options = options.EnvOptions();

  std::vector<std::unique_ptr<HopSampler>> samplers;
  std::vector<std::unique_ptr<DriveEnv>> envs;
  std::string names;
  for (const geometry::Problem* p : problems) {
    samplers.push_back(std::make_unique<HopSampler>(*p, options));
    envs.push_back(std::make_unique<DriveEnv>(*p, env_options));
    names += (names.empty() ? "" : "+") + (p->scene_name.empty() ? "?" : p->scene_name);
  }
  std::vector<std::unique_ptr<GeneratedProblem>> held_out;
  const std::vector<std::pair<const geometry::Problem*, HopTask>> held_out_hops =
      HeldOutHops(options, &held_out);

  DdpgOptions agent_options = options.ddpg;
  agent_options.env = env_options;
  DdpgAgent agent(*envs.front(), agent_options, seed);
  Rng rng(seed ^ 0x9e3779b97f4a7c15ULL);  // the hops' stream, apart from the agent's

  HopControllerFile file =
      NewControllerFile(options, names, static_cast<int>(held_out_hops.size()));
  auto snapshot = [&file](const DdpgAgent& a) {
    const auto& p = a.evaluation_actor().parameters();
    file.actor_parameters.assign(p.data(), p.data() + p.size());
  };
  double best = -1.0;
  std::vector<float> best_parameters;
  auto evaluate = [&] {
    snapshot(agent);
    const DdpgWaypointController current(file, "training");
    const double rate = SuccessRate(current, held_out_hops, options.tolerance);
    ++result.evaluations;
    if (rate > best) {
      best = rate;
      best_parameters = file.actor_parameters;
    }
    return rate;
  };

  // The held-out success rate decides, not the log's rule (which is never asked); no curve.
  TrajectoryConvergenceOptions every;
  every.eval_interval = static_cast<int>(options.eval_interval);
  ContinuousTrainingLog log(every, options.max_episodes, deadline, /*record_curve=*/false);
  bool reached = false;
  long failed_draws = 0;
  HopTask hop;
  while (!log.Done()) {
    const int k = UniformInt(rng, static_cast<int>(envs.size()));
    if (!samplers[k]->Draw(rng, &hop)) {
      if (++failed_draws > 1000) break;
      continue;
    }
    envs[k]->SetEpisode(hop.from, hop.waypoint, options.tolerance, hop.max_steps);
    agent.set_env(*envs[k]);
    const DriveEpisode stats = agent.TrainEpisode(log.episodes(), deadline);
    if (log.Record(stats, 0.0) && evaluate() >= options.success_threshold) {
      reached = true;
      break;
    }
  }
  result.episodes = log.episodes();
  if (result.evaluations == 0) evaluate();
  result.env_steps = agent.env_steps();
  result.train_s = SecondsSince(t0);
  result.held_out_success = best;
  result.held_out_hops = static_cast<int>(held_out_hops.size());
  result.status = reached ? method::Status::kExact : method::Status::kTimeout;
  char rate[64];
  std::snprintf(rate, sizeof rate, "held-out success %.1f%% of %d hops", 100.0 * best,
                result.held_out_hops);
  result.note = std::string(rate) + (reached ? " (threshold reached)" : " (threshold not reached)");
  if (failed_draws > 1000) result.note += "; the training scenes gave too few hops";

  file.actor_parameters = best_parameters;
  file.train_s = result.train_s;
  file.episodes = result.episodes;
  file.held_out_success = best;
  result.controller = std::make_unique<DdpgWaypointController>(
      file, save_path.empty() ? std::string("training") : save_path);
  if (!save_path.empty()) result.controller->Save(save_path);
  return result;
}

HopTrainingResult TrainHopController(const HopTrainingOptions& options, uint64_t seed,
                                     Clock::time_point deadline, const std::string& save_path) {
  if (const std::string bad = options.Validate(); !bad.empty()) {
    throw method::ConfigError("", 0, "hop controller training: " + bad);
  }
  const auto t0 = Clock::now();
  std::vector<std::unique_ptr<GeneratedProblem>> train;
  std::vector<const geometry::Problem*> problems;
  for (const uint64_t s : options.train_scene_seeds) {
    train.push_back(std::make_unique<GeneratedProblem>(s, options.scenes));
    problems.push_back(&train.back()->problem);
  }
  HopTrainingResult result = TrainHopController(problems, options, seed, deadline, "");
  // The scenes are named by their seeds (reproducible from the options alone), and the time
  // counts their generation too.
  HopControllerFile file = result.controller->file();
  file.train_scenes.clear();
  file.train_scene_seeds = options.train_scene_seeds;
  result.train_s = SecondsSince(t0);
  file.train_s = result.train_s;
  result.controller = std::make_unique<DdpgWaypointController>(
      std::move(file), save_path.empty() ? std::string("training") : save_path);
  if (!save_path.empty()) result.controller->Save(save_path);
  return result;
}

}  // namespace planbench::learners
