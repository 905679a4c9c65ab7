#include "learners/common/policy_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/errors.h"

namespace planbench::learners {
namespace {

// The next line into `text`; an end of file is a ConfigError at the last line read.
void NextLine(std::istream& in, const std::string& path, const std::string& expected,
              std::string* text, int* line) {
  if (!std::getline(in, *text)) {
    throw geometry::ConfigError(path, *line, "unexpected end of file, expected " + expected);
  }
  ++*line;
}

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string PolicyShape::ToString() const {
  std::ostringstream ss;
  ss << "nx=" << nx << " ny=" << ny << " headings=" << headings << " actions=" << actions
     << " step=" << step;
  return ss.str();
}

PolicyHeader OpenPolicyFile(const std::string& path, const PolicyFormat& format,
                            std::ifstream* file, int* line) {
  file->open(path);
  if (!*file) throw geometry::ConfigError(path, 0, "cannot open the " + format.noun + " file");
  std::istream& in = *file;
  *line = 0;
  PolicyHeader h;
  std::string text;
  NextLine(in, path, format.magic, &text, line);
  if (text != format.magic) {
    throw geometry::ConfigError(
        path, *line, "not a " + format.noun + ": the first line must be " + format.magic);
  }
  bool have_shape = false;
  const std::string count_line = "'" + format.count_key + " N'";
  while (h.count_line == 0) {
    NextLine(in, path, count_line, &text, line);
    std::istringstream ss(text);
    std::string key;
    ss >> key;
    if (key == "method") {
      ss >> h.method;
    } else if (key == "scene") {
      ss >> h.scene;
      if (h.scene == "-") h.scene.clear();
    } else if (key == "shape") {
      auto& s = h.shape;
      if (!(ss >> s.nx >> s.ny >> s.headings >> s.actions >> s.step) || s.nx <= 0 || s.ny <= 0 ||
          s.headings <= 0 || s.actions <= 0 || s.step <= 0) {
        throw geometry::ConfigError(
            path, *line, "shape expects five positive integers: NX NY HEADINGS ACTIONS STEP");
      }
      have_shape = true;
    } else if (Has(format.keys, key)) {
      ss >> h.keys[key];
    } else if (key == "setting") {
      std::string k, v;
      ss >> k;
      std::getline(ss, v);
      if (!v.empty() && v[0] == ' ') v.erase(0, 1);
      h.settings[k] = v;
    } else if (key == format.count_key) {
      std::string before = have_shape ? "" : "'shape'";
      for (const std::string& r : format.required) {
        if (h.keys.count(r) == 0) before += (before.empty() ? "'" : " and '") + r + "'";
      }
      if (!before.empty()) {
        throw geometry::ConfigError(path, *line, "'" + format.count_key + "' before " + before);
      }
      if (!(ss >> h.count) || h.count <= 0) {
        throw geometry::ConfigError(path, *line, format.count_key + " expects a positive count");
      }
      h.count_line = *line;
    } else {
      throw geometry::ConfigError(path, *line, "unknown key '" + key + "'");
    }
  }
  return h;
}

PolicyHeader ReadPolicyHeader(const std::string& path, const PolicyFormat& format) {
  std::ifstream in;
  int line = 0;
  return OpenPolicyFile(path, format, &in, &line);
}

template <class T>
std::vector<T> ReadPolicyNumbers(std::istream& in, const std::string& path,
                                 const PolicyHeader& header, int per_line, int* line) {
  std::vector<T> numbers;
  numbers.reserve(static_cast<size_t>(header.count));
  std::string text;
  while (static_cast<long>(numbers.size()) < header.count) {
    NextLine(in, path, "more numbers", &text, line);
    std::istringstream ss(text);
    T v;
    int in_line = 0;
    while (ss >> v) {
      if (!std::isfinite(v)) throw geometry::ConfigError(path, *line, "a value is not finite");
      numbers.push_back(v);
      ++in_line;
    }
    if (!ss.eof() || (per_line > 0 && in_line != per_line)) {
      throw geometry::ConfigError(path, *line,
                                  per_line > 0
                                      ? "expected " + std::to_string(per_line) + " numbers a line"
                                      : std::string("malformed line of numbers"));
    }
    if (static_cast<long>(numbers.size()) > header.count) {
      throw geometry::ConfigError(
          path, *line,
          "more numbers than the " + std::to_string(header.count) + " the header announces");
    }
  }
  return numbers;
}

template <class T>
void WritePolicyFile(const std::string& path, const PolicyFormat& format,
                     const PolicyHeader& header, const std::vector<T>& numbers, int per_line) {
  std::ofstream out(path);
  if (!out) {
    throw geometry::ConfigError(path, 0, "cannot open the " + format.noun + " file for writing");
  }
  out << format.magic << "\n";
  out << "method " << header.method << "\n";
  out << "scene " << (header.scene.empty() ? "-" : header.scene) << "\n";
  const auto& s = header.shape;
  out << "shape " << s.nx << " " << s.ny << " " << s.headings << " " << s.actions << " " << s.step
      << "\n";
  for (const std::string& key : format.keys) {
    const auto it = header.keys.find(key);
    out << key << " " << (it == header.keys.end() ? "" : it->second) << "\n";
  }
  for (const auto& [k, v] : header.settings) {
    if (k.find_first_of(" \n") == std::string::npos && v.find('\n') == std::string::npos) {
      out << "setting " << k << " " << v << "\n";
    }
  }
  out << format.count_key << " " << numbers.size() << "\n";
  out.precision(std::numeric_limits<T>::max_digits10);
  for (size_t i = 0; i < numbers.size(); ++i) {
    out << numbers[i] << ((i + 1) % per_line == 0 || i + 1 == numbers.size() ? "\n" : " ");
  }
  out.flush();
  if (!out) throw geometry::ConfigError(path, 0, "cannot write the " + format.noun + " file");
}

std::string CheckPolicyParameter(const std::string& path,
                                 PolicyHeader (*read)(const std::string& path)) {
  if (path.empty()) return "";
  try {
    read(path);
  } catch (const geometry::ConfigError& e) {
    return std::string("policy: ") + e.what();
  }
  return "";
}

std::map<std::string, std::string> PolicySettings(std::map<std::string, std::string> values) {
  values.erase("save");
  values.erase("policy");
  return values;
}

template std::vector<double> ReadPolicyNumbers<double>(std::istream&, const std::string&,
                                                       const PolicyHeader&, int, int*);
template std::vector<float> ReadPolicyNumbers<float>(std::istream&, const std::string&,
                                                     const PolicyHeader&, int, int*);
template void WritePolicyFile<double>(const std::string&, const PolicyFormat&, const PolicyHeader&,
                                      const std::vector<double>&, int);
template void WritePolicyFile<float>(const std::string&, const PolicyFormat&, const PolicyHeader&,
                                     const std::vector<float>&, int);

}  // namespace planbench::learners
