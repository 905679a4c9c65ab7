#include "bench/runner.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/record.h"
#include "bench/registry.h"
#include "bench/solve.h"
#include "geometry/errors.h"
#include "geometry/world.h"
#include "results/ompl_log.h"
#include "results/report.h"
#include "results/tools.h"

namespace planbench::bench {
namespace {

using Clock = std::chrono::steady_clock;
using geometry::ConfigError;
using nlohmann::json;

volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void MakeDirectory(const std::string& path) {
  std::string partial;
  std::stringstream parts(path);
  std::string part;
  if (!path.empty() && path[0] == '/') partial = "/";
  while (std::getline(parts, part, '/')) {
    if (part.empty()) continue;
    partial += part + "/";
    if (::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
      throw ConfigError(path, 0,
                        std::string("cannot create the directory: ") + std::strerror(errno));
    }
  }
}

/// Writes a whole buffer, retrying short writes.
bool WriteAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

void WriteFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw geometry::SystemError(path + ": cannot write the file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw geometry::SystemError(path + ": cannot write the file: " + std::strerror(errno));
}

std::string FormatClock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

/// Progress on stderr: a bar redrawn in place on a terminal, one line per run otherwise. The
/// ETA uses each label's mean duration so far (the overall mean for labels not seen yet).
class Progress {
 public:
  Progress(ProgressStyle style, int total, int jobs) : total_(total), jobs_(std::max(1, jobs)) {
    style_ = style == ProgressStyle::kAuto
                 ? (::isatty(STDERR_FILENO) ? ProgressStyle::kBar : ProgressStyle::kLines)
                 : style;
  }

  void Start(const std::vector<std::string>& remaining_labels) {
    remaining_ = remaining_labels;
    Draw();
  }

  void Finished(const std::string& label, const std::string& scene, uint64_t seed,
                const std::string& status, bool solved, double seconds) {
    ++done_;
    if (status == "crash" || status == "timeout") ++failures_;
    if (!solved) ++unsolved_;
    auto& d = durations_[label];
    d.first += seconds;
    d.second += 1;
    const auto it = std::find(remaining_.begin(), remaining_.end(), label);
    if (it != remaining_.end()) remaining_.erase(it);
    if (style_ == ProgressStyle::kLines) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g s", seconds);
      std::cerr << "[" << done_ << "/" << total_ << "] " << label << " on " << scene << " seed "
                << seed << ": " << status << (solved ? ", solved" : "") << ", " << buf << " | "
                << failures_ << " failed | elapsed " << FormatClock(Elapsed()) << " | ETA "
                << FormatClock(Eta()) << "\n";
    } else {
      Draw();
    }
  }

  void Tick() {
    if (style_ == ProgressStyle::kBar) Draw();
  }

  void End() {
    if (style_ == ProgressStyle::kBar) std::cerr << "\n";
  }

 private:
  double Elapsed() const { return Seconds(Clock::now() - start_); }

  double Eta() const {
    if (remaining_.empty()) return 0.0;
    double total = 0.0;
    int n = 0;
    for (const auto& [label, d] : durations_) {
      total += d.first;
      n += d.second;
    }
    if (n == 0) return -1.0;
    const double overall = total / n;
    double eta = 0.0;
    for (const auto& label : remaining_) {
      const auto it = durations_.find(label);
      eta += it == durations_.end() ? overall : it->second.first / it->second.second;
    }
    return eta / jobs_;
  }

  void Draw() {
    if (style_ != ProgressStyle::kBar) return;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    std::string bar(filled, '#');
    bar += std::string(kWidth - filled, '-');
    std::cerr << "\r[" << bar << "] " << done_ << "/" << total_ << " runs, " << failures_
              << " failed, " << unsolved_ << " unsolved, elapsed " << FormatClock(Elapsed())
              << ", ETA " << FormatClock(Eta()) << "\033[K" << std::flush;
  }

  ProgressStyle style_;
  int total_, jobs_;
  int done_ = 0, failures_ = 0, unsolved_ = 0;
  Clock::time_point start_ = Clock::now();
  std::map<std::string, std::pair<double, int>> durations_;
  std::vector<std::string> remaining_;
};

/// A run in flight: a query run (index into x.runs) or a training (index into x.trainings).
struct Child {
  pid_t pid = -1;
  size_t run = 0;
  bool training = false;
  int record_fd = -1, output_fd = -1;
  std::string record, output;
  Clock::time_point start, deadline;
  bool timed_out = false;
};

constexpr size_t kOutputKeep = 64 * 1024;  // bytes of a child's output kept for runs.log

/// A run's identity; a run that loads a training's policy has the file in its parameters.
RunSpec SpecOf(const Experiment& x, const PlannedRun& run, const std::string& out_dir) {
  const MethodEntry& m = x.methods[run.method];
  RunSpec spec{m.method,
               m.label,
               x.scenes[run.scene].scene.name,
               run.seed,
               m.budget,
               m.params,
               m.time_limit_default};
  if (run.training >= 0) spec.params[m.policy_parameter] = PolicyPath(out_dir, m, run.seed);
  return spec;
}

// The process's address-space size in bytes (what RLIMIT_AS compares with), 0 if unknown.
rlim_t MappedBytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  if (!(statm >> pages)) return 0;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

/// A training's identity: its scene is the train set's name.
RunSpec TrainingSpecOf(const Experiment& x, const PlannedTraining& t) {
  const MethodEntry& m = x.methods[t.method];
  return RunSpec{m.method,
                 m.label,
                 x.train_sets[m.train_set].name,
                 t.seed,
                 m.budget,
                 m.params,
                 m.time_limit_default};
}

std::vector<std::string> TrainSceneNames(const Experiment& x, const PlannedTraining& t) {
  std::vector<std::string> names;
  for (const auto& e : x.train_sets[x.methods[t.method].train_set].scenes)
    names.push_back(e.scene.name);
  return names;
}

/// What a child does first: dies with the runner, sends its output to the runner, limits its
/// memory to the budget.
void ChildPrologue(const MethodEntry& m, int output_fd, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed runner leaves no orphan behind
  if (::getppid() != parent) ::_exit(111);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ::dup2(output_fd, STDOUT_FILENO);
  ::dup2(output_fd, STDERR_FILENO);
  ::close(output_fd);
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, STDIN_FILENO);
  struct rlimit core = {0, 0};
  ::setrlimit(RLIMIT_CORE, &core);
  rlim_t bytes = static_cast<rlim_t>(m.budget.memory_limit_mb * 1024.0 * 1024.0);
  // AddressSanitizer reserves terabytes of address space at startup (its shadow memory and its
  // allocator's region: reserved, not backed), and RLIMIT_AS counts them: a plain limit fails
  // the run's first mmap. So in an ASan build the limit starts from what is already mapped; it
  // still bounds what the run maps, and an allocation past it ends in ASan's report.
  if (BuiltWithAddressSanitizer()) bytes += MappedBytes();
  struct rlimit as = {bytes, bytes};
  ::setrlimit(RLIMIT_AS, &as);
}

/// Flushes what the child printed and sends its record, leaving without running any of the
/// parent's exit handlers.
[[noreturn]] void ChildExit(int record_fd, const std::string& text) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::_exit(WriteAll(record_fd, text) ? 0 : 112);
}

/// The child of a training: builds the method, trains on the set's problems, saves the policy
/// and sends the training record.
[[noreturn]] void TrainChild(const Experiment& x, const PlannedTraining& t,
                             const std::vector<geometry::Problem>& problems,
                             const std::string& out_dir, int record_fd, int output_fd,
                             pid_t parent) {
  const MethodEntry& m = x.methods[t.method];
  ChildPrologue(m, output_fd, parent);
  const RunSpec spec = TrainingSpecOf(x, t);
  const auto names = TrainSceneNames(x, t);
  const std::string path = PolicyPath(out_dir, m, t.seed);
  const auto t0 = Clock::now();
  const auto fail = [&](const std::string& note) {
    return MakeTrainingFailureRecord(spec, geometry::Status::kCrash, Seconds(Clock::now() - t0),
                                     names, note)
        .dump();
  };
  std::string text;
  try {
    std::string error;
    auto method = MakeMethod(m.method, m.settings, &error);
    if (!method) throw std::runtime_error(error);
    std::vector<const geometry::Problem*> pointers;
    for (const auto& p : problems) pointers.push_back(&p);
    std::remove(path.c_str());  // a file left by an earlier, killed training is not this one's
    const geometry::TrainingResult result = method->Train(pointers, m.budget, t.seed, path);
    const bool saved = (result.status == geometry::Status::kExact ||
                        result.status == geometry::Status::kTimeout) &&
                       ::access(path.c_str(), R_OK) == 0;
    text = MakeTrainingRecord(spec, result, names, saved ? path : "").dump();
  } catch (const std::bad_alloc&) {
    text = fail("out of memory: the training exceeded its memory limit of " +
                std::to_string(static_cast<long>(m.budget.memory_limit_mb)) + " MB");
  } catch (const std::exception& e) {
    text = fail(std::string("the training threw: ") + e.what());
  } catch (...) {
    text = fail("the training threw an unknown exception");
  }
  ChildExit(record_fd, text);
}

/// The child of a query run: builds the method (with its training's policy when it has one),
/// solves and sends the record.
[[noreturn]] void RunChild(const Experiment& x, const PlannedRun& run,
                           const geometry::Problem& problem, const std::string& out_dir,
                           int record_fd, int output_fd, pid_t parent) {
  const MethodEntry& m = x.methods[run.method];
  ChildPrologue(m, output_fd, parent);
  const RunSpec spec = SpecOf(x, run, out_dir);
  const auto t0 = Clock::now();
  std::string text;
  try {
    std::string error;
    std::vector<std::string> settings = m.settings;
    if (run.training >= 0)
      settings.push_back(m.policy_parameter + "=" + spec.params.at(m.policy_parameter));
    auto method = MakeMethod(m.method, settings, &error);
    if (!method) throw std::runtime_error(error);
    nlohmann::json record = SolveAndRecord(*method, problem, spec, m.smooth);
    if (run.training >= 0) record["training_set"] = x.train_sets[m.train_set].name;
    text = record.dump();
  } catch (const std::bad_alloc&) {
    text =
        MakeFailureRecord(spec, geometry::Status::kCrash, Seconds(Clock::now() - t0),
                          "out of memory: the run exceeded its memory limit of " +
                              std::to_string(static_cast<long>(m.budget.memory_limit_mb)) + " MB")
            .dump();
  } catch (const ConfigError& e) {
    // Configuration was validated before the first run; what is left is input that only the
    // problem shows wrong (a policy file saved for another scene's shape).
    text = MakeFailureRecord(spec, geometry::Status::kCrash, Seconds(Clock::now() - t0),
                             std::string("bad input for this scene: ") + e.what())
               .dump();
  } catch (const std::exception& e) {
    text = MakeFailureRecord(spec, geometry::Status::kCrash, Seconds(Clock::now() - t0),
                             std::string("the method threw: ") + e.what())
               .dump();
  } catch (...) {
    text = MakeFailureRecord(spec, geometry::Status::kCrash, Seconds(Clock::now() - t0),
                             "the method threw an unknown exception")
               .dump();
  }
  ChildExit(record_fd, text);
}

std::string Tail(const std::string& s, size_t n) {
  std::string t = s.size() > n ? s.substr(s.size() - n) : s;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}

/// The record of a finished child: its own, or a failure record saying what happened.
json Conclude(const Experiment& x, const Child& c, int status, const struct rusage& usage,
              double grace_s, const std::string& out_dir) {
  const RunSpec spec =
      c.training ? TrainingSpecOf(x, x.trainings[c.run]) : SpecOf(x, x.runs[c.run], out_dir);
  const auto MakeFailureRecord = [&](const RunSpec& spec, geometry::Status status, double wall,
                                     const std::string& note) {
    return c.training ? MakeTrainingFailureRecord(spec, status, wall,
                                                  TrainSceneNames(x, x.trainings[c.run]), note)
                      : bench::MakeFailureRecord(spec, status, wall, note);
  };
  const double wall = Seconds(Clock::now() - c.start);
  const std::string said = Tail(c.output, 400);
  json record;
  if (c.timed_out) {
    char note[160];
    std::snprintf(note, sizeof note,
                  "killed by the runner after %.3g s (time limit %.3g s + grace %.3g s)", wall,
                  spec.budget.time_limit_s, grace_s);
    record = MakeFailureRecord(spec, geometry::Status::kTimeout, wall, note);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      record = json::parse(c.record);
    } catch (const json::exception&) {
      record = MakeFailureRecord(spec, geometry::Status::kCrash, wall,
                                 "the run sent a malformed record");
    }
  } else if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    record = MakeFailureRecord(spec, geometry::Status::kCrash, wall,
                               "killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) +
                                   ")" + (said.empty() ? "" : ": " + said));
  } else {
    record = MakeFailureRecord(spec, geometry::Status::kCrash, wall,
                               "exited with status " + std::to_string(WEXITSTATUS(status)) +
                                   " without a record" + (said.empty() ? "" : ": " + said));
  }
  // Peak resident set of the child (Linux reports kilobytes), like OMPL's "memory" column.
  record["memory_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return record;
}

std::tuple<std::string, std::string, uint64_t> KeyOf(const json& r) {
  return {r.at("label").get<std::string>(), r.at("scene").get<std::string>(),
          r.at("seed").get<uint64_t>()};
}

}  // namespace

std::string RunnerOptions::Validate() const {
  if (out_dir.empty()) return "--out must name a directory";
  if (jobs < 1 || jobs > 256) return "--jobs must be in [1, 256]";
  if (!(grace_s >= 0.0) || !std::isfinite(grace_s)) return "grace_s must be >= 0";
  if (grace_s > geometry::kMaxTimeLimitS) {
    return "--grace must be at most 1e6 s (about 11.6 days; the clock cannot represent much "
           "longer deadlines)";
  }
  if (!(grace_fraction >= 0.0) || !std::isfinite(grace_fraction) || grace_fraction > 100.0)
    return "grace_fraction must be in [0, 100]";
  if (shards < 1 || shards > 100000) return "--shard K/N needs N in [1, 100000]";
  if (shard < 0 || shard >= shards) return "--shard K/N needs 0 <= K < N";
  return "";
}

double ExpectedRunCost(const MethodEntry& method) {
  const double limit = method.budget.time_limit_s;
  const bool whole = method.capabilities.anytime || method.capabilities.learns;
  return 0.01 + (whole ? limit : 0.1 * limit);
}

std::vector<size_t> ShardRuns(const Experiment& x, int shard, int shards) {
  std::vector<size_t> order(x.runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<double> cost(x.runs.size());
  for (size_t i = 0; i < cost.size(); ++i) cost[i] = ExpectedRunCost(x.methods[x.runs[i].method]);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(static_cast<size_t>(std::max(1, shards)), 0.0);
  std::vector<size_t> mine;
  for (size_t i : order) {
    const size_t k = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[k] += cost[i];
    if (static_cast<int>(k) == shard) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() < 7 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash != std::string::npos) {
    const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
    if (digits(k) && digits(n)) {
      const int kk = std::stoi(k), nn = std::stoi(n);
      if (nn >= 1 && kk < nn) return {kk, nn};
    }
  }
  throw ConfigError(
      "--shard", 0,
      "must be K/N with 0 <= K < N (K counts from 0, as SLURM_ARRAY_TASK_ID), not '" + text + "'");
}

std::vector<json> ReadRecordFile(const std::string& path, bool repair, std::string* warning) {
  std::vector<json> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // A record is written with its newline in one write: no newline means it was cut short.
      if (warning)
        *warning = path + ":" + std::to_string(line) + ": dropped an incomplete last record";
      if (repair && ::truncate(path.c_str(), static_cast<off_t>(pos)) != 0) {
        throw ConfigError(path, line, "cannot cut the incomplete last record");
      }
      break;
    }
    const std::string row = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      json r = json::parse(row);
      KeyOf(r);
      records.push_back(std::move(r));
    } catch (const json::exception& e) {
      throw ConfigError(path, line, std::string("malformed record: ") + e.what());
    }
  }
  return records;
}

results::ExperimentInfo ReadExperimentInfo(const std::string& dir) {
  const std::string path = dir + "/experiment.json";
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "cannot open file (is this the --out of a planbench run?)");
  try {
    return results::ExperimentInfoFromJson(json::parse(in));
  } catch (const std::exception& e) {
    throw ConfigError(path, 0, e.what());
  }
}

ReportSummary GenerateReport(const std::string& dir, const results::ExperimentInfo& info,
                             double wall_s) {
  ReportSummary summary;
  const std::string records_path = dir + "/records.jsonl";
  std::string warning;
  std::vector<results::Run> all;
  int line = 0;
  for (const auto& r : ReadRecordFile(records_path, false, &warning)) {
    ++line;
    try {
      all.push_back(results::RunFromJson(r));
    } catch (const std::exception& e) {
      throw ConfigError(records_path, line, e.what());
    }
  }
  const auto runs = results::SelectRuns(info, all);
  summary.records = static_cast<int>(runs.size());

  results::OmplLogOptions log_options;
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  log_options.hostname = host;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  log_options.date = date;
  {
    std::ifstream cpu("/proc/cpuinfo");
    std::string l;
    while (std::getline(cpu, l)) {
      if (l.rfind("model name", 0) == 0) {
        log_options.cpu_info = l + "\n";
        break;
      }
    }
  }
  std::vector<std::string> logs;
  try {
    logs = results::WriteOmplLogs(dir, info, runs, log_options);
  } catch (const std::exception& e) {
    throw ConfigError(dir + "/ompl", 0, e.what());
  }
  const auto db = results::BuildDatabase(dir, logs);
  summary.notes.push_back(db.message);

  results::ReportOptions options;
  options.wall_time_s = wall_s;
  options.trainings = results::SelectTrainings(info, all);
  try {
    // Twice: the figures read the tables' CSV files, and the report shows the figures.
    results::WriteReport(dir, info, runs, options);
    const auto figures = results::DrawFigures(dir);
    summary.notes.push_back(figures.message);
    options.figures = figures.files;
    options.notes = summary.notes;
    results::WriteReport(dir, info, runs, options);
  } catch (const std::exception& e) {
    throw ConfigError(dir + "/report.md", 0, e.what());
  }
  if (!warning.empty()) summary.notes.push_back(warning);
  return summary;
}

namespace {

/// Installs the runner's SIGINT/SIGTERM handler and puts the old ones back when it goes, on
/// every way out (an exception included).
class SignalGuard {
 public:
  SignalGuard() {
    struct sigaction sa = {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
    g_interrupted = 0;
  }
  ~SignalGuard() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

/// A file descriptor closed when it goes.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

/// How the progress names a configuration's trainings.
std::string TrainingLabel(const MethodEntry& m) { return m.label + " (training)"; }

/// "" when a training record says it saved a policy that is there to load; else why not.
std::string TrainingOutcome(const json& record) {
  const std::string status = record.value("status", "crash");
  const auto file = record.find("policy_file");
  if (file != record.end() && file->is_string()) {
    if (::access(file->get<std::string>().c_str(), R_OK) == 0) return "";
    return "its policy file " + file->get<std::string>() + " is missing";
  }
  const std::string note = record.value("note", "");
  return "training " + status + (note.empty() ? "" : ": " + note);
}

[[noreturn]] void ThrowSystem(const std::string& what) {
  throw geometry::SystemError("planbench run: " + what + ": " + std::strerror(errno));
}

/// The runs of one `planbench run` in flight: launching children, waiting for their output,
/// exits and deadlines, and recording each as it ends. Whatever way it is left (an interrupt,
/// an exception), the destructor kills and reaps the children still running.
class RunPool {
 public:
  RunPool(const Experiment& x, const RunnerOptions& options,
          const std::vector<geometry::Problem>& problems,
          const std::vector<std::vector<geometry::Problem>>& train_problems,
          std::map<size_t, std::string>& trained, int records_fd, int log_fd,
          const std::string& records_path, Progress& progress, RunnerSummary& summary)
      : x_(x),
        options_(options),
        problems_(problems),
        train_problems_(train_problems),
        trained_(trained),
        records_fd_(records_fd),
        log_fd_(log_fd),
        records_path_(records_path),
        progress_(progress),
        summary_(summary) {}
  ~RunPool() { KillAll(); }
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  /// Runs `todo` (indices into x.runs, or into x.trainings), `options.jobs` at a time, until
  /// done or interrupted.
  void RunAll(const std::vector<size_t>& todo, bool training) {
    size_t next = 0;
    while ((next < todo.size() || !active_.empty()) && !g_interrupted) {
      while (active_.size() < static_cast<size_t>(options_.jobs) && next < todo.size()) {
        const size_t index = todo[next++];
        if (!training && !Untrained(index).empty()) {
          RecordUntrained(index);
          continue;
        }
        Launch(index, training);
      }
      WaitForEvents();
      CollectFinished();
      progress_.Tick();
    }
    if (g_interrupted) {
      KillAll();
      summary_.interrupted = true;
    }
  }

 private:
  /// Why run `index` cannot load its training's policy ("" when it can, or has no training).
  std::string Untrained(size_t index) const {
    const long t = x_.runs[index].training;
    if (t < 0) return "";
    const auto it = trained_.find(static_cast<size_t>(t));
    return it == trained_.end() ? "its training has no record" : it->second;
  }

  /// Records a run whose training saved no policy, without running it: there is nothing to load.
  void RecordUntrained(size_t index) {
    const PlannedRun& run = x_.runs[index];
    const MethodEntry& m = x_.methods[run.method];
    json record = MakeFailureRecord(
        SpecOf(x_, run, options_.out_dir), geometry::Status::kCrash, 0.0,
        "not run: the training of " + m.label + " seed " + std::to_string(run.seed) + " on " +
            x_.train_sets[m.train_set].name + " saved no policy (" + Untrained(index) + ")");
    record["training_set"] = x_.train_sets[m.train_set].name;
    Append(record);
    ++summary_.ran;
    ++summary_.failures;
    progress_.Finished(m.label, x_.scenes[run.scene].scene.name, run.seed, "crash", false, 0.0);
  }

  void Append(const json& record) {
    if (!WriteAll(records_fd_, record.dump() + "\n"))
      ThrowSystem("cannot append a record to " + records_path_);
    ::fdatasync(records_fd_);
  }

  /// Forks the child of run (or training) `index`, with its record and output pipes and its
  /// deadline.
  void Launch(size_t index, bool training) {
    Child c;
    c.run = index;
    c.training = training;
    int rec[2], out[2];
    if (::pipe2(rec, O_CLOEXEC) != 0) ThrowSystem("pipe");
    if (::pipe2(out, O_CLOEXEC) != 0) {
      ::close(rec[0]);
      ::close(rec[1]);
      ThrowSystem("pipe");
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    c.start = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {rec[0], rec[1], out[0], out[1]}) ::close(fd);
      ThrowSystem("fork");
    }
    if (pid == 0) {
      ::close(rec[0]);
      ::close(out[0]);
      for (const Child& other : active_) {
        ::close(other.record_fd);
        ::close(other.output_fd);
      }
      if (training) {
        const PlannedTraining& t = x_.trainings[index];
        TrainChild(x_, t, train_problems_[x_.methods[t.method].train_set], options_.out_dir, rec[1],
                   out[1], parent_);
      }
      const PlannedRun& run = x_.runs[index];
      RunChild(x_, run, problems_[run.scene], options_.out_dir, rec[1], out[1], parent_);
    }
    ::close(rec[1]);
    ::close(out[1]);
    c.pid = pid;
    c.record_fd = rec[0];
    c.output_fd = out[0];
    const double limit = x_.methods[training ? x_.trainings[index].method : x_.runs[index].method]
                             .budget.time_limit_s;
    const double margin = limit * (1.0 + options_.grace_fraction) + options_.grace_s;
    c.deadline = c.start +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(margin));
    active_.push_back(std::move(c));
  }

  /// Waits for output, an exit (its pipes close) or the nearest deadline, and reads what came.
  void WaitForEvents() {
    std::vector<pollfd> fds;
    std::vector<std::pair<size_t, bool>> owner;  // (child, is record pipe)
    auto wake = Clock::now() + std::chrono::milliseconds(250);
    for (size_t i = 0; i < active_.size(); ++i) {
      wake = std::min(wake, active_[i].deadline);
      if (active_[i].record_fd >= 0) {
        fds.push_back({active_[i].record_fd, POLLIN, 0});
        owner.push_back({i, true});
      }
      if (active_[i].output_fd >= 0) {
        fds.push_back({active_[i].output_fd, POLLIN, 0});
        owner.push_back({i, false});
      }
    }
    const int timeout_ms =
        std::max(0, static_cast<int>(std::ceil(Seconds(wake - Clock::now()) * 1000.0)));
    const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
    if (ready < 0 && errno != EINTR) ThrowSystem("poll");
    for (size_t k = 0; ready > 0 && k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& c = active_[owner[k].first];
      int& fd = owner[k].second ? c.record_fd : c.output_fd;
      char buf[65536];
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) {
        std::string& sink = owner[k].second ? c.record : c.output;
        sink.append(buf, static_cast<size_t>(n));
        if (!owner[k].second && sink.size() > 2 * kOutputKeep)
          sink.erase(0, sink.size() - kOutputKeep);
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        ::close(fd);
        fd = -1;
      }
    }
  }

  /// Kills the children past their deadline, then reaps and records those whose pipes are both
  /// closed (or that were killed).
  void CollectFinished() {
    const auto now = Clock::now();
    for (auto it = active_.begin(); it != active_.end();) {
      if (!it->timed_out && now >= it->deadline) {
        ::kill(it->pid, SIGKILL);
        it->timed_out = true;
      }
      const bool closed = it->record_fd < 0 && it->output_fd < 0;
      if (!closed && !it->timed_out) {
        ++it;
        continue;
      }
      // Killed: collect it now rather than wait on pipes that a grandchild might hold.
      CloseFds(*it);
      int status = 0;
      struct rusage usage = {};
      while (::wait4(it->pid, &status, 0, &usage) < 0 && errno == EINTR) {
      }
      const Child done = std::move(*it);
      it = active_.erase(it);
      Record(done, status, usage);
    }
  }

  /// Appends the run's record (flushed to disk) and its output to runs.log.
  void Record(const Child& c, int status, const struct rusage& usage) {
    const size_t method = c.training ? x_.trainings[c.run].method : x_.runs[c.run].method;
    const uint64_t seed = c.training ? x_.trainings[c.run].seed : x_.runs[c.run].seed;
    const MethodEntry& m = x_.methods[method];
    const std::string& scene =
        c.training ? x_.train_sets[m.train_set].name : x_.scenes[x_.runs[c.run].scene].scene.name;
    const double grace = options_.grace_s + options_.grace_fraction * m.budget.time_limit_s;
    const json record = Conclude(x_, c, status, usage, grace, options_.out_dir);
    Append(record);
    if (c.training) trained_[c.run] = TrainingOutcome(record);
    if (log_fd_ >= 0 && !c.output.empty()) {
      WriteAll(log_fd_, "== " + m.label + " on " + scene + " seed " + std::to_string(seed) +
                            (c.training ? " (training)" : "") + "\n" + c.output +
                            (c.output.back() == '\n' ? "" : "\n"));
    }
    const std::string status_name = record.value("status", "crash");
    ++summary_.ran;
    if (status_name == "crash" || status_name == "timeout") ++summary_.failures;
    // A training has its own key in the ETA: it lasts far longer than the runs that load it.
    progress_.Finished(c.training ? TrainingLabel(m) : m.label, scene, seed, status_name,
                       record.value("solved", false), Seconds(Clock::now() - c.start));
  }

  static void CloseFds(Child& c) {
    if (c.record_fd >= 0) ::close(c.record_fd);
    if (c.output_fd >= 0) ::close(c.output_fd);
    c.record_fd = c.output_fd = -1;
  }

  void KillAll() {
    for (Child& c : active_) {
      ::kill(c.pid, SIGKILL);
      CloseFds(c);
      while (::waitpid(c.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
    active_.clear();
  }

  const Experiment& x_;
  const RunnerOptions& options_;
  const std::vector<geometry::Problem>& problems_;
  const std::vector<std::vector<geometry::Problem>>& train_problems_;
  std::map<size_t, std::string>& trained_;  ///< training index -> "" saved, or why not
  const int records_fd_, log_fd_;
  const std::string& records_path_;
  Progress& progress_;
  RunnerSummary& summary_;
  const pid_t parent_ = ::getpid();
  std::vector<Child> active_;
};

/// A shard's directory says which shard it holds (shard.json): resuming it as another shard, or
/// as the whole experiment, would mix shares.
void CheckShardFile(const RunnerOptions& options) {
  const std::string path = options.out_dir + "/shard.json";
  std::ifstream in(path);
  if (!in) return;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw ConfigError(path, 0, std::string("malformed: ") + e.what());
  }
  const int k = j.value("shard", -1), n = j.value("shards", -1);
  if (k != options.shard || n != options.shards) {
    throw ConfigError(path, 0,
                      "this directory holds shard " + std::to_string(k) + "/" + std::to_string(n) +
                          ", not " + std::to_string(options.shard) + "/" +
                          std::to_string(options.shards) + ": give each shard its own --out");
  }
}

/// The runs of the experiment (of its shard) that records.jsonl does not hold yet (all without
/// `resume`); `existing` receives the records that are there.
std::vector<size_t> RunsToDo(const Experiment& x, const RunnerOptions& options,
                             const std::string& records_path, RunnerSummary* summary,
                             std::vector<json>* existing_out) {
  struct stat st;
  if (!options.resume && ::stat(records_path.c_str(), &st) == 0 && st.st_size > 0) {
    throw ConfigError(records_path, 0,
                      "holds the records of an earlier run: pass --resume to finish that "
                      "experiment, or choose an empty --out");
  }
  std::string warning;
  const auto existing = ReadRecordFile(records_path, options.resume, &warning);
  if (!warning.empty()) std::cerr << "planbench run: " << warning << "\n";
  std::set<std::tuple<std::string, std::string, uint64_t>> done;
  for (const auto& r : existing) {
    if (!IsTrainingRecord(r)) done.insert(KeyOf(r));
  }
  *existing_out = existing;
  std::vector<size_t> todo;
  for (size_t i : ShardRuns(x, options.shard, options.shards)) {
    const auto& r = x.runs[i];
    if (done.count({x.methods[r.method].label, x.scenes[r.scene].scene.name, r.seed})) {
      ++summary->skipped;
    } else {
      todo.push_back(i);
    }
  }
  return todo;
}

/// The trainings that `existing` does not hold; `trained` receives the outcome of those it does
/// (resume never retrains a seed whose training is recorded). A recorded policy whose file is
/// gone is refused rather than silently retrained.
std::vector<size_t> TrainingsToDo(const Experiment& x, const std::vector<json>& existing,
                                  const std::string& records_path,
                                  std::map<size_t, std::string>* trained, RunnerSummary* summary) {
  std::map<std::tuple<std::string, std::string, uint64_t>, std::pair<const json*, int>> recorded;
  int line = 0;
  for (const auto& r : existing) {
    ++line;
    if (IsTrainingRecord(r)) recorded.emplace(KeyOf(r), std::make_pair(&r, line));
  }
  std::vector<size_t> todo;
  for (size_t i = 0; i < x.trainings.size(); ++i) {
    const PlannedTraining& t = x.trainings[i];
    const MethodEntry& m = x.methods[t.method];
    const auto it = recorded.find({m.label, x.train_sets[m.train_set].name, t.seed});
    if (it == recorded.end()) {
      todo.push_back(i);
      continue;
    }
    ++summary->skipped;
    const json& r = *it->second.first;
    const std::string outcome = TrainingOutcome(r);
    if (r.contains("policy_file") && r["policy_file"].is_string() && !outcome.empty()) {
      throw ConfigError(records_path, it->second.second,
                        "the training of " + m.label + " seed " + std::to_string(t.seed) +
                            " is recorded, but " + outcome.substr(4) +
                            ": restore it, or delete that record to train again");
    }
    (*trained)[i] = outcome;
  }
  return todo;
}

}  // namespace

void RefuseShardedTraining(const Experiment& x, int shards) {
  if (shards <= 1 || x.trainings.empty()) return;
  const std::string& where = x.train_sets.front().where;
  const auto colon = where.rfind(':');
  throw ConfigError(where.substr(0, colon), std::stoi(where.substr(colon + 1)),
                    "train_scenes cannot be sharded (--shard, planbench slurm): a run on a test "
                    "scene needs the policy its training saved in the same --out; run this "
                    "experiment without shards");
}

bool BuiltWithAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

RunnerSummary RunExperiment(const Experiment& x, const RunnerOptions& options) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw ConfigError("planbench run", 0, bad);
  RefuseShardedTraining(x, options.shards);
  MakeDirectory(options.out_dir);
  const std::string records_path = options.out_dir + "/records.jsonl";
  RunnerSummary summary;
  CheckShardFile(options);
  std::vector<json> existing;
  const std::vector<size_t> todo = RunsToDo(x, options, records_path, &summary, &existing);
  std::map<size_t, std::string> trained;
  const std::vector<size_t> train_todo =
      TrainingsToDo(x, existing, records_path, &trained, &summary);
  existing.clear();
  summary.planned = static_cast<int>(todo.size() + train_todo.size()) + summary.skipped;
  for (size_t i : train_todo)
    MakeDirectory(options.out_dir + "/policies/" + x.methods[x.trainings[i].method].label);
  if (options.shards > 1) {
    WriteFile(options.out_dir + "/shard.json",
              json{{"shard", options.shard}, {"shards", options.shards}}.dump() + "\n");
  }

  const results::ExperimentInfo info = MakeExperimentInfo(x);
  WriteFile(options.out_dir + "/experiment.json", results::ToJson(info).dump(1) + "\n");

  // One collision world per scene, built here and shared with every child by fork.
  std::vector<geometry::Problem> problems;
  for (const auto& s : x.scenes) problems.push_back(s.scene.MakeProblem(s.scene.BuildWorld()));
  std::vector<std::vector<geometry::Problem>> train_problems;
  for (const auto& set : x.train_sets) {
    train_problems.emplace_back();
    for (const auto& s : set.scenes)
      train_problems.back().push_back(s.scene.MakeProblem(s.scene.BuildWorld()));
  }

  const Fd records_fd(
      ::open(records_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
  if (records_fd.get() < 0)
    throw ConfigError(records_path, 0, std::string("cannot open: ") + std::strerror(errno));
  const Fd log_fd(::open((options.out_dir + "/runs.log").c_str(),
                         O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));

  Progress progress(options.progress, static_cast<int>(todo.size() + train_todo.size()),
                    options.jobs);
  {
    std::vector<std::string> labels;
    for (size_t i : train_todo) labels.push_back(TrainingLabel(x.methods[x.trainings[i].method]));
    for (size_t i : todo) labels.push_back(x.methods[x.runs[i].method].label);
    progress.Start(labels);
  }
  const auto t0 = Clock::now();
  {
    const SignalGuard signals;
    RunPool pool(x, options, problems, train_problems, trained, records_fd.get(), log_fd.get(),
                 records_path, progress, summary);
    // Every training first: the runs on the test scenes load what they saved.
    pool.RunAll(train_todo, /*training=*/true);
    if (!g_interrupted) pool.RunAll(todo, /*training=*/false);
  }
  progress.End();
  summary.wall_s = Seconds(Clock::now() - t0);
  if (!summary.interrupted && options.report) GenerateReport(options.out_dir, info, summary.wall_s);
  return summary;
}

}  // namespace planbench::bench
