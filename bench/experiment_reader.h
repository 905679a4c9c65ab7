#pragma once
/// What the experiment reader's two files share (bench/experiment.cc, the file and its
/// configurations; bench/experiment_scenes.cc, its scenes): the YAML walker whose failures name
/// the file and line, and the reading of one scene entry. Not for use outside them.

#include <limits.h>
#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "bench/experiment.h"
#include "method/errors.h"

namespace planbench::bench::experiment_internal {

using method::ConfigError;

inline std::string Directory(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

inline std::string Relative(const std::string& base_file, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : Directory(base_file) + "/" + path;
}

inline std::string Canonical(const std::string& path) {
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : path;
}

/// Walks one file's YAML tree; every failure names the file and the node's line.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  int Line(const YAML::Node& node) const {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : 0;
  }
  std::string Where(const YAML::Node& node) const {
    return file_ + ":" + std::to_string(std::max(1, Line(node)));
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    throw ConfigError(file_, Line(node), what);
  }

  void ExpectMap(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& required,
                 const std::set<std::string>& optional) const {
    if (!node.IsMap()) Fail(node, where + " must be a mapping");
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(kv.first, where + " has a key that is not a name");
      const std::string key = kv.first.Scalar();
      if (!required.count(key) && !optional.count(key)) {
        std::string valid;
        for (const auto* set : {&required, &optional}) {
          for (const auto& k : *set) valid += (valid.empty() ? "" : ", ") + k;
        }
        Fail(kv.first, "unknown key '" + key + "' in " + where + " (valid: " + valid + ")");
      }
    }
    for (const auto& key : required) {
      if (!node[key]) Fail(node, "missing key '" + key + "' in " + where);
    }
  }

  std::string Text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(node, what + " must be a non-empty string");
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) Fail(node, what + " must be a number");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
      Fail(node, what + " must be a number, not '" + s + "'");
    if (!std::isfinite(v)) Fail(node, what + " must be finite, not " + s);
    return v;
  }

  double Positive(const YAML::Node& node, const std::string& what) const {
    const double v = Number(node, what);
    if (!(v > 0.0)) Fail(node, what + " must be > 0, not " + node.Scalar());
    return v;
  }

  long long Integer(const YAML::Node& node, const std::string& what, long long min,
                    long long max = LLONG_MAX) const {
    if (!node.IsScalar()) Fail(node, what + " must be an integer");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
      Fail(node, what + " must be an integer, not '" + s + "'");
    }
    if (v < min) Fail(node, what + " must be >= " + std::to_string(min) + ", not " + s);
    if (v > max) Fail(node, what + " must be at most " + std::to_string(max) + ", not " + s);
    return v;
  }

  bool Bool(const YAML::Node& node, const std::string& what) const {
    if (node.IsScalar()) {
      const std::string& s = node.Scalar();
      if (s == "true") return true;
      if (s == "false") return false;
    }
    Fail(node, what + " must be true or false");
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// One entry of `scenes:` (or of `train_scenes:`/`test_scenes:`): a built-in name or a file,
/// `generate:` with the generator's options, or `file:` a map given a query.
SceneEntry ReadScene(const Reader& r, const YAML::Node& node);

}  // namespace planbench::bench::experiment_internal
