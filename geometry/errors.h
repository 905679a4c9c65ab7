#pragma once
/// The one exception type of the edges (loading scenes, parsing configs).

#include <stdexcept>
#include <string>

namespace planbench::geometry {

/// A configuration or input error; what() reads `FILE:LINE: what is wrong` (line when known).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(Format(file, line, what)), file_(file), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string Format(const std::string& file, int line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  int line_;
};

}  // namespace planbench::geometry
