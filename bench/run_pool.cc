#include "bench/run_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/record.h"
#include "bench/record_file.h"
#include "bench/run_child.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

constexpr size_t kOutputKeep = 64 * 1024;  // bytes of a child's output kept for runs.log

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
  const auto MakeFailureRecord = [&](const RunSpec& spec, method::Status status, double wall,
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
    record = MakeFailureRecord(spec, method::Status::kTimeout, wall, note);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      record = json::parse(c.record);
    } catch (const json::exception&) {
      record =
          MakeFailureRecord(spec, method::Status::kCrash, wall, "the run sent a malformed record");
    }
  } else if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    record = MakeFailureRecord(spec, method::Status::kCrash, wall,
                               "killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) +
                                   ")" + (said.empty() ? "" : ": " + said));
  } else {
    record = MakeFailureRecord(spec, method::Status::kCrash, wall,
                               "exited with status " + std::to_string(WEXITSTATUS(status)) +
                                   " without a record" + (said.empty() ? "" : ": " + said));
  }
  // Peak resident set of the child (Linux reports kilobytes), like OMPL's "memory" column.
  record["memory_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return record;
}

[[noreturn]] void ThrowSystem(const std::string& what) {
  throw method::SystemError("planbench run: " + what + ": " + std::strerror(errno));
}

void CloseFds(Child& c) {
  if (c.record_fd >= 0) ::close(c.record_fd);
  if (c.output_fd >= 0) ::close(c.output_fd);
  c.record_fd = c.output_fd = -1;
}

}  // namespace

SignalGuard::SignalGuard() {
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &old_int_);
  ::sigaction(SIGTERM, &sa, &old_term_);
  g_interrupted = 0;
}

SignalGuard::~SignalGuard() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

bool InterruptRequested() { return g_interrupted != 0; }

std::string TrainingLabel(const MethodEntry& m) { return m.label + " (training)"; }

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

RunPool::RunPool(const Experiment& x, const RunnerOptions& options,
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
      summary_(summary),
      parent_(::getpid()) {}

RunPool::~RunPool() { KillAll(); }

void RunPool::RunAll(const std::vector<size_t>& todo, bool training) {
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

/// Why run `index` cannot load its training's policy ("" when it can, or has no training).
std::string RunPool::Untrained(size_t index) const {
  const long t = x_.runs[index].training;
  if (t < 0) return "";
  const auto it = trained_.find(static_cast<size_t>(t));
  return it == trained_.end() ? "its training has no record" : it->second;
}

/// Records a run whose training saved no policy, without running it: there is nothing to load.
void RunPool::RecordUntrained(size_t index) {
  const PlannedRun& run = x_.runs[index];
  const MethodEntry& m = x_.methods[run.method];
  json record = MakeFailureRecord(
      SpecOf(x_, run, options_.out_dir), method::Status::kCrash, 0.0,
      "not run: the training of " + m.label + " seed " + std::to_string(run.seed) + " on " +
          x_.train_sets[m.train_set].name + " saved no policy (" + Untrained(index) + ")");
  record["training_set"] = x_.train_sets[m.train_set].name;
  Append(record);
  ++summary_.ran;
  ++summary_.failures;
  progress_.Finished(m.label, x_.scenes[run.scene].scene.name, run.seed, "crash", false, 0.0);
}

void RunPool::Append(const json& record) {
  if (!WriteAll(records_fd_, record.dump() + "\n"))
    ThrowSystem("cannot append a record to " + records_path_);
  ::fdatasync(records_fd_);
}

/// Forks the child of run (or training) `index`, with its record and output pipes and its
/// deadline.
void RunPool::Launch(size_t index, bool training) {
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
  const double limit =
      x_.methods[training ? x_.trainings[index].method : x_.runs[index].method].budget.time_limit_s;
  const double margin = limit * (1.0 + options_.grace_fraction) + options_.grace_s;
  c.deadline =
      c.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(margin));
  active_.push_back(std::move(c));
}

/// Waits for output, an exit (its pipes close) or the nearest deadline, and reads what came.
void RunPool::WaitForEvents() {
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
void RunPool::CollectFinished() {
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
void RunPool::Record(const Child& c, int status, const struct rusage& usage) {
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

void RunPool::KillAll() {
  for (Child& c : active_) {
    ::kill(c.pid, SIGKILL);
    CloseFds(c);
    while (::waitpid(c.pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  active_.clear();
}

}  // namespace planbench::bench
