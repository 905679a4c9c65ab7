#include "bench/run_child.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bench/record_file.h"
#include "bench/registry.h"
#include "bench/runner.h"
#include "bench/solve.h"
#include "geometry/check_count.h"
#include "method/errors.h"
#include "method/stopwatch.h"

namespace planbench::bench {
namespace {

using method::Clock;
using method::SecondsSince;

// The process's address-space size in bytes (what RLIMIT_AS compares with), 0 if unknown.
rlim_t MappedBytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  if (!(statm >> pages)) return 0;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

/// Makes the pages that fork shares with the runner the child's own now, before the method's
/// clock starts: its heap, stack and the data segments of the program and its libraries, the
/// tables that lazy binding writes included (MADV_POPULATE_WRITE). Without it the first write
/// to each was a copy-on-write fault inside the timed region: at 10-16 us a fault on this
/// machine (a VM), they made a child's cold first solution of rrt-connect on P1 about twice a
/// plain OMPL program's (scripts/cold-overhead; README, "Budgets and determinism"); the heap and
/// stack alone were half of it. It takes about 2 ms a run, outside the clock, and adds about
/// 1 MB to a run's peak memory (`memory_mb`: data pages that the run would not have touched).
/// The code of the libraries is left to fault in as in a fresh process: mapping it all ahead
/// would add its 30 MB to every run's peak memory. Anonymous mappings (large allocations, the
/// scenes' worlds, thread stacks) are left alone too: populating them would copy what the run
/// only reads. A kernel without this advice (before Linux 5.14) refuses it, and the run goes on
/// as before. Not in an AddressSanitizer build, whose timings mean nothing: there it made astar
/// on an empty scene miss a 50 ms time limit that the runner kills at (the ASan run of
/// Compare.SeedsAnIteratingPlannerLostToTheTimeLimit...; the prologue's time counts from fork).
void OwnWrittenPages() {
  if (BuiltWithAddressSanitizer()) return;
#ifdef MADV_POPULATE_WRITE
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    unsigned long begin = 0, end = 0;
    char perms[5] = {0};
    if (std::sscanf(line.c_str(), "%lx-%lx %4s", &begin, &end, perms) != 3) continue;
    const bool file = line.find('/') != std::string::npos;
    const bool own =
        line.find("[heap]") != std::string::npos || line.find("[stack]") != std::string::npos;
    if (perms[0] == 'r' && perms[1] == 'w' && perms[3] == 'p' && (file || own)) {
      ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
    }
  }
#endif
}

/// What a child does first: dies with the runner, sends its output to the runner, limits its
/// memory to the budget, makes the pages it shares with the runner its own (OwnWrittenPages).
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
  OwnWrittenPages();
}

/// Flushes what the child printed and sends its record, leaving without running any of the
/// parent's exit handlers.
[[noreturn]] void ChildExit(int record_fd, const std::string& text) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::_exit(WriteAll(record_fd, text) ? 0 : 112);
}

}  // namespace

RunSpec SpecOf(const Experiment& x, const PlannedRun& run, const std::string& out_dir) {
  const MethodEntry& m = x.methods[run.method];
  RunSpec spec{m.method, m.label,  x.scenes[run.scene].scene.name, run.seed,
               m.budget, m.params, m.time_limit_default,           m.closed_loop};
  if (run.training >= 0) spec.params[m.policy_parameter] = PolicyPath(out_dir, m, run.seed);
  return spec;
}

RunSpec TrainingSpecOf(const Experiment& x, const PlannedTraining& t) {
  const MethodEntry& m = x.methods[t.method];
  return RunSpec{m.method, m.label,  x.train_sets[m.train_set].name, t.seed,
                 m.budget, m.params, m.time_limit_default,           m.closed_loop};
}

std::vector<std::string> TrainSceneNames(const Experiment& x, const PlannedTraining& t) {
  std::vector<std::string> names;
  for (const auto& e : x.train_sets[x.methods[t.method].train_set].scenes)
    names.push_back(e.scene.name);
  return names;
}

void TrainChild(const Experiment& x, const PlannedTraining& t,
                const std::vector<geometry::Problem>& problems, const std::string& out_dir,
                int record_fd, int output_fd, pid_t parent) {
  const MethodEntry& m = x.methods[t.method];
  ChildPrologue(m, output_fd, parent);
  const RunSpec spec = TrainingSpecOf(x, t);
  const auto names = TrainSceneNames(x, t);
  const std::string path = PolicyPath(out_dir, m, t.seed);
  const auto t0 = Clock::now();
  const auto fail = [&](const std::string& note) {
    return MakeTrainingFailureRecord(spec, method::Status::kCrash, SecondsSince(t0), names, note)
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
    const double checks_at_start = static_cast<double>(geometry::CollisionChecks());
    method::TrainingResult result = method->Train(pointers, m.budget, t.seed, path);
    for (auto& e : result.learning_curve)  // counted from the training's start
      if (e.checks) *e.checks -= checks_at_start;
    const bool saved =
        (result.status == method::Status::kExact || result.status == method::Status::kTimeout) &&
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

void RunChild(const Experiment& x, const PlannedRun& run, const geometry::Problem& problem,
              const std::string& out_dir, int record_fd, int output_fd, pid_t parent) {
  const MethodEntry& m = x.methods[run.method];
  ChildPrologue(m, output_fd, parent);
  const RunSpec spec = SpecOf(x, run, out_dir);
  const auto t0 = Clock::now();
  const auto fail = [&](const std::string& note) {
    return MakeFailureRecord(spec, method::Status::kCrash, SecondsSince(t0), note).dump();
  };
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
    text = fail("out of memory: the run exceeded its memory limit of " +
                std::to_string(static_cast<long>(m.budget.memory_limit_mb)) + " MB");
  } catch (const method::ConfigError& e) {
    // Configuration was validated before the first run; what is left is input that only the
    // problem shows wrong (a policy file saved for another scene's shape).
    text = fail(std::string("bad input for this scene: ") + e.what());
  } catch (const std::exception& e) {
    text = fail(std::string("the method threw: ") + e.what());
  } catch (...) {
    text = fail("the method threw an unknown exception");
  }
  ChildExit(record_fd, text);
}

}  // namespace planbench::bench
