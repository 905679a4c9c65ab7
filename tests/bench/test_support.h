#pragma once
// Helpers of the bench tests: temporary directories, files, and the planbench binary run as a
// child process with the test-only methods enabled.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace planbench::bench::testing {

/// A fresh directory under /tmp, removed with its contents when the object goes.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/planbench-test-XXXXXX";
    path_ = ::mkdtemp(tmpl);
  }
  ~TempDir() {
    const std::string cmd = "rm -rf '" + path_ + "'";
    [[maybe_unused]] const int rc = std::system(cmd.c_str());
  }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  std::string l;
  while (std::getline(s, l)) {
    if (!l.empty()) lines.push_back(l);
  }
  return lines;
}

/// The run records of a run directory (DIR/records.jsonl), one JSON object a line.
inline std::vector<nlohmann::json> Records(const std::string& dir) {
  std::vector<nlohmann::json> out;
  for (const auto& l : Lines(ReadText(dir + "/records.jsonl")))
    out.push_back(nlohmann::json::parse(l));
  return out;
}

/// What a finished planbench command said.
struct Result {
  int status = -1;  ///< exit status, or 128 + signal
  std::string out, err;
};

/// Which external report tools a test wants (each costs a Python start of a second or more).
struct Tools {
  bool figures = false;   ///< results/figures.py
  bool database = false;  ///< ompl_benchmark_statistics
};

/// Starts planbench with the arguments, stdout and stderr into files; returns its pid. The
/// tools a test does not want are pointed nowhere, so the report says they are missing.
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& out_file,
                   const std::string& err_file, Tools tools = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("PLANBENCH_TEST_METHODS", "1", 1);
    if (!tools.figures) ::setenv("PLANBENCH_FIGURES_SCRIPT", "/nonexistent/figures.py", 1);
    if (!tools.database)
      ::setenv("PLANBENCH_OMPL_STATISTICS", "/nonexistent/ompl_benchmark_statistics", 1);
    if (!std::freopen(out_file.c_str(), "w", stdout) ||
        !std::freopen(err_file.c_str(), "w", stderr))
      ::_exit(126);
    std::vector<char*> argv;
    std::string binary = PLANBENCH_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

inline int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Runs planbench to the end.
inline Result Planbench(const std::vector<std::string>& args, Tools tools = {}) {
  char tmpl[] = "/tmp/planbench-cli-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  Result r;
  r.status = Wait(Spawn(args, dir + "/out", dir + "/err", tools));
  r.out = ReadText(dir + "/out");
  r.err = ReadText(dir + "/err");
  const std::string cmd = "rm -rf '" + dir + "'";
  [[maybe_unused]] const int rc = std::system(cmd.c_str());
  return r;
}

}  // namespace planbench::bench::testing
