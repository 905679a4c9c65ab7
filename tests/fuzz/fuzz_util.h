#pragma once
// What the libFuzzer targets share: the input written to a file (the loaders read files, and
// that is the path a user's input takes), and the one outcome allowed besides success, a
// method::ConfigError. Anything else escaping, a crash, a leak or a sanitizer report is a bug.

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace planbench::fuzz {

/// A folder of this process for the input's files (/dev/shm when there is one: no disk writes).
inline const std::string& Dir() {
  static const std::string dir = [] {
    const std::string base = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string d = base + "/planbench_fuzz_" + std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  return dir;
}

/// Writes `text` to Dir()/name and returns the path.
inline std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = Dir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

/// Splits the input at the first `separator` line: the part before and the part after (empty
/// when there is none). Targets that read two files (map and scenario, YAML and PGM) use it, and
/// their seeds hold both parts.
inline std::pair<std::string, std::string> Split(const std::string& data,
                                                 const std::string& separator) {
  const auto at = data.find(separator);
  if (at == std::string::npos) return {data, ""};
  return {data.substr(0, at), data.substr(at + separator.size())};
}

}  // namespace planbench::fuzz
