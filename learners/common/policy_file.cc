#include "learners/common/policy_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "maps/input.h"
#include "maps/scene.h"
#include "method/errors.h"

namespace planbench::learners {
namespace {

// The next line into `text`; an end of file is a ConfigError at the last line read.
void NextLine(std::istream& in, const std::string& path, const std::string& expected,
              std::string* text, int* line) {
  if (!std::getline(in, *text)) {
    throw method::ConfigError(path, *line, "unexpected end of file, expected " + expected);
  }
  ++*line;
}

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The most numbers a policy file may announce (a Q-table of a 1024 x 1024 lattice with 8
// headings and 16 actions): the count is checked before anything is allocated.
constexpr long kMaxPolicyNumbers = 1L << 27;
// The most headings or actions of a policy's shape, and the longest step.
constexpr int kMaxShapeField = 64;
constexpr int kMaxStep = 1024;

// Whether the rest of `ss` is blank.
bool AtEnd(std::istringstream& ss) {
  std::string rest;
  return !(ss >> rest);
}

// An integer setting of the header ("setting actions 8"), if it is there and is one.
bool IntSetting(const PolicyHeader& h, const std::string& key, long* value) {
  const auto it = h.settings.find(key);
  if (it == h.settings.end()) return false;
  std::istringstream ss(it->second);
  return static_cast<bool>(ss >> *value) && AtEnd(ss);
}

}  // namespace

std::string PolicyShape::ToString() const {
  std::ostringstream ss;
  ss << "nx=" << nx << " ny=" << ny << " headings=" << headings << " actions=" << actions
     << " step=" << step;
  return ss.str();
}

const PolicyHeader& RequireTableSize(const std::string& path, const PolicyHeader& h) {
  if (h.count != h.shape.size()) {
    throw method::ConfigError(path, h.count_line,
                              "values expects the table size " + std::to_string(h.shape.size()) +
                                  " (" + h.shape.ToString() + ")");
  }
  return h;
}

namespace {

// The header's `shape NX NY HEADINGS ACTIONS STEP` (the rest of its line in `ss`), checked
// against the largest lattice the suite builds.
PolicyShape ReadShape(std::istringstream& ss, const std::string& path, int line) {
  PolicyShape s;
  if (!(ss >> s.nx >> s.ny >> s.headings >> s.actions >> s.step) || !AtEnd(ss) || s.nx <= 0 ||
      s.ny <= 0 || s.headings <= 0 || s.actions <= 0 || s.step <= 0) {
    throw method::ConfigError(path, line,
                              "shape expects five positive integers: NX NY HEADINGS ACTIONS STEP");
  }
  if (static_cast<long>(s.nx) * s.ny > maps::kMaxLatticePoints || s.headings > kMaxShapeField ||
      s.actions > kMaxShapeField || s.step > kMaxStep) {
    throw method::ConfigError(
        path, line,
        "shape " + s.ToString() + " is beyond the largest the suite builds (NX x NY <= " +
            std::to_string(maps::kMaxLatticePoints) + ", headings and actions <= " +
            std::to_string(kMaxShapeField) + ", step <= " + std::to_string(kMaxStep) + ")");
  }
  return s;
}

// The header's count of numbers (the rest of the `count_key` line in `ss`).
long ReadCount(std::istringstream& ss, const std::string& path, int line,
               const std::string& count_key) {
  long count = 0;
  if (!(ss >> count) || !AtEnd(ss) || count <= 0) {
    throw method::ConfigError(path, line, count_key + " expects a positive count");
  }
  if (count > kMaxPolicyNumbers) {
    throw method::ConfigError(path, line,
                              count_key + " " + std::to_string(count) +
                                  " is more than the largest policy read (" +
                                  std::to_string(kMaxPolicyNumbers) + " numbers)");
  }
  return count;
}

}  // namespace

PolicyHeader OpenPolicyFile(const std::string& path, const PolicyFormat& format,
                            std::ifstream* file, int* line) {
  // A device or a FIFO is refused before it is opened (opening a FIFO would block).
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) maps::CheckInputFile(path, format.noun + " file");
  file->open(path);
  if (!*file) throw method::ConfigError(path, 0, "cannot open the " + format.noun + " file");
  std::istream& in = *file;
  *line = 0;
  PolicyHeader h;
  std::string text;
  NextLine(in, path, format.magic, &text, line);
  if (text != format.magic) {
    throw method::ConfigError(path, *line,
                              "not a " + format.noun + ": the first line must be " + format.magic);
  }
  bool have_shape = false;
  const std::string count_line = "'" + format.count_key + " N'";
  std::map<std::string, int> seen;  // each key (and each setting) once, with its line
  while (h.count_line == 0) {
    NextLine(in, path, count_line, &text, line);
    std::istringstream ss(text);
    std::string key;
    ss >> key;
    std::string id = key;
    if (key == "setting") {
      std::istringstream peek(text);
      std::string word, name;
      peek >> word >> name;
      id = "setting " + name;
    }
    if (!key.empty()) {
      const auto [it, fresh] = seen.emplace(id, *line);
      if (!fresh) {
        throw method::ConfigError(path, *line,
                                  "duplicated key '" + id + "' (lines " +
                                      std::to_string(it->second) + " and " + std::to_string(*line) +
                                      ")");
      }
    }
    // At most one word: a value with spaces is a damaged line (an empty one is the writer's
    // for an unnamed method or scene).
    auto one_word = [&](std::string* value) {
      ss >> *value;
      if (!AtEnd(ss)) throw method::ConfigError(path, *line, key + " expects one word");
    };
    if (key == "method") {
      one_word(&h.method);
    } else if (key == "scene") {
      one_word(&h.scene);
      if (h.scene == "-") h.scene.clear();
    } else if (key == "shape") {
      h.shape = ReadShape(ss, path, *line);
      have_shape = true;
    } else if (Has(format.keys, key)) {
      one_word(&h.keys[key]);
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
        throw method::ConfigError(path, *line, "'" + format.count_key + "' before " + before);
      }
      h.count = ReadCount(ss, path, *line, format.count_key);
      h.count_line = *line;
    } else {
      throw method::ConfigError(path, *line, "unknown key '" + key + "'");
    }
  }
  // The settings it was trained with must agree with its shape: a file whose header says
  // `setting actions 8` over a 4-action shape has been edited or damaged.
  for (const auto& [key, value] : {std::pair<const char*, int>{"actions", h.shape.actions},
                                   {"headings", h.shape.headings},
                                   {"step", h.shape.step}}) {
    long setting = 0;
    if (IntSetting(h, key, &setting) && setting != value) {
      throw method::ConfigError(path, seen["setting " + std::string(key)],
                                std::string("setting ") + key + " " + std::to_string(setting) +
                                    " contradicts the shape (" + h.shape.ToString() + ")");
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
  // The count is bounded (kMaxPolicyNumbers), but a file may announce more than it holds: the
  // vector grows with what is read, so a false count allocates nothing.
  numbers.reserve(static_cast<size_t>(std::min(header.count, 1L << 16)));
  std::string text;
  while (static_cast<long>(numbers.size()) < header.count) {
    NextLine(in, path, "more numbers", &text, line);
    std::istringstream ss(text);
    T v;
    int in_line = 0;
    while (ss >> v) {
      if (!std::isfinite(v)) throw method::ConfigError(path, *line, "a value is not finite");
      numbers.push_back(v);
      ++in_line;
    }
    if (!ss.eof()) {
      throw method::ConfigError(path, *line,
                                "number " + std::to_string(in_line + 1) +
                                    " of the line is malformed or out of range (not a finite " +
                                    (sizeof(T) == 4 ? "float" : "double") + ")");
    }
    if (per_line > 0 && in_line != per_line) {
      throw method::ConfigError(path, *line,
                                "expected " + std::to_string(per_line) + " numbers a line, found " +
                                    std::to_string(in_line));
    }
    if (static_cast<long>(numbers.size()) > header.count) {
      throw method::ConfigError(
          path, *line,
          "more numbers than the " + std::to_string(header.count) + " the header announces");
    }
  }
  // Nothing may follow: a table with a row too many would otherwise be read with its rows
  // shifted against the shape.
  while (std::getline(in, text)) {
    ++*line;
    if (text.find_first_not_of(" \t\r") != std::string::npos) {
      throw method::ConfigError(path, *line,
                                "more numbers than the " + std::to_string(header.count) +
                                    " the header announces (shape " + header.shape.ToString() +
                                    ")");
    }
  }
  return numbers;
}

template <class T>
void WritePolicyFile(const std::string& path, const PolicyFormat& format,
                     const PolicyHeader& header, const std::vector<T>& numbers, int per_line) {
  std::ofstream out(path);
  if (!out) {
    throw method::ConfigError(path, 0, "cannot open the " + format.noun + " file for writing");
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
  if (!out) throw method::ConfigError(path, 0, "cannot write the " + format.noun + " file");
}

void CheckPolicyMethod(const std::string& path, const PolicyHeader& header,
                       const std::string& method) {
  if (method.empty() || header.method == method) return;
  throw method::ConfigError(path, 0,
                            "the policy was saved by method '" + header.method + "' (shape " +
                                header.shape.ToString() + "); " + method +
                                " loads only its own policies");
}

std::string CheckPolicyParameter(const std::string& path,
                                 PolicyHeader (*read)(const std::string& path),
                                 const std::string& method) {
  if (path.empty()) return "";
  try {
    CheckPolicyMethod(path, read(path), method);
  } catch (const method::ConfigError& e) {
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
