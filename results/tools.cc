#include "results/tools.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#ifndef PLANBENCH_FIGURES_SCRIPT
#define PLANBENCH_FIGURES_SCRIPT "results/figures.py"
#endif

namespace planbench::results {
namespace {

bool Executable(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

}  // namespace

std::string FindProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return Executable(name) ? name : "";
  std::stringstream path(EnvOr("PATH", "/usr/local/bin:/usr/bin:/bin"));
  std::string dir;
  while (std::getline(path, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (Executable(candidate)) return candidate;
  }
  return "";
}

int RunProgram(const std::vector<std::string>& argv, const std::string& log_file) {
  if (argv.empty()) return -1;
  const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) return -1;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    return -1;
  }
  if (pid == 0) {
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(log);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

ToolOutcome BuildDatabase(const std::string& dir, const std::vector<std::string>& logs) {
  ToolOutcome out;
  const std::string tool =
      FindProgram(EnvOr("PLANBENCH_OMPL_STATISTICS", "ompl_benchmark_statistics"));
  if (tool.empty()) {
    out.message =
        "`results.db` not built: ompl_benchmark_statistics (Debian package ompl-demos) is not "
        "installed";
    return out;
  }
  out.available = true;
  const std::string db = dir + "/results.db";
  ::unlink(db.c_str());
  std::vector<std::string> argv = {tool};
  argv.insert(argv.end(), logs.begin(), logs.end());
  argv.push_back("-d");
  argv.push_back(db);
  const int status = RunProgram(argv, dir + "/tools.log");
  out.ok = status == 0;
  if (out.ok) {
    out.message =
        "`results.db`: Planner Arena database built by ompl_benchmark_statistics from `ompl/*.log`";
    out.files.push_back("results.db");
  } else {
    out.message = "`results.db` not built: ompl_benchmark_statistics exited with status " +
                  std::to_string(status) + " (see `tools.log`)";
  }
  return out;
}

std::string FiguresScript() {
  if (const char* env = std::getenv("PLANBENCH_FIGURES_SCRIPT")) return env;
  // An installed binary (PREFIX/bin) finds PREFIX/share/planbench/figures.py; a binary in the
  // build tree, the source's.
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<size_t>(n));
    dir = dir.substr(0, dir.rfind('/'));
    const std::string installed = dir + "/../share/planbench/figures.py";
    if (::access(installed.c_str(), R_OK) == 0) return installed;
  }
  return PLANBENCH_FIGURES_SCRIPT;
}

ToolOutcome DrawFigures(const std::string& dir) {
  ToolOutcome out;
  const std::string python = FindProgram(EnvOr("PLANBENCH_PYTHON", "/usr/bin/python3"));
  const std::string script = FiguresScript();
  if (python.empty() || ::access(script.c_str(), R_OK) != 0) {
    out.message =
        "figures not drawn: " + (python.empty() ? std::string("/usr/bin/python3 not found")
                                                : "no figure script at " + script);
    return out;
  }
  out.available = true;
  const int status = RunProgram({python, script, dir}, dir + "/tools.log");
  out.ok = status == 0;
  // Whatever the script managed to draw is listed, even when it failed part way.
  if (DIR* d = ::opendir((dir + "/figures").c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      const auto ends_with = [&](const char* suffix) {
        const std::string x(suffix);
        return name.size() > x.size() && name.compare(name.size() - x.size(), x.size(), x) == 0;
      };
      if (ends_with(".png") || ends_with(".gif")) out.files.push_back("figures/" + name);
    }
    ::closedir(d);
  }
  std::sort(out.files.begin(), out.files.end());
  if (out.ok) {
    out.message =
        "`figures/`: " + std::to_string(out.files.size()) + " figures drawn by results/figures.py";
  } else {
    out.message = "figures: results/figures.py exited with status " + std::to_string(status) +
                  " (see `tools.log`; a missing matplotlib is Debian package python3-matplotlib)";
  }
  return out;
}

}  // namespace planbench::results
