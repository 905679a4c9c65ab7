#pragma once
/// The two exception types of the edges. The error policy (README, "Errors"): bad input (a file,
/// a parameter, a command-line value) is a ConfigError and exit status 2; a failure of the
/// machine (fork, pipe, disk, memory) is a SystemError, exit status 3 from a command or a
/// `crash` record from a run, never 2; a method's failure on a problem is a status in its record.

#include <stdexcept>
#include <string>

namespace planbench::method {

/// A configuration or input error; what() reads `FILE:LINE: what is wrong` (line when known;
/// just `what is wrong` when there is no file, as for a method's parameters).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(Format(file, line, what)), file_(file), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string Format(const std::string& file, int line, const std::string& what) {
    if (file.empty()) return what;
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  int line_;
};

/// A failure of the machine, not of the input: fork, pipe, wait or a write that failed.
class SystemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace planbench::method
