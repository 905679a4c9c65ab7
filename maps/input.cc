#include "maps/input.h"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "geometry/errors.h"

namespace planbench::maps {
namespace {

using geometry::ConfigError;

// Nodes visited by the tree check before it gives up: aliases can make a small file a huge
// tree ("billion laughs"); the check visits each aliased node once, and this bounds the rest.
constexpr size_t kMaxYamlNodes = 4'000'000;

class TreeCheck {
 public:
  TreeCheck(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  void Visit(const YAML::Node& node) {
    if (!node.IsMap() && !node.IsSequence()) return;
    // An alias is the same node again: its mark is the anchor's, so each is checked once.
    if (node.Mark().pos >= 0 && !seen_.insert(node.Mark().pos).second) return;
    if (++visited_ > kMaxYamlNodes) {
      throw ConfigError(file_, YamlLine(node, 0),
                        "the YAML tree has more than " + std::to_string(kMaxYamlNodes) +
                            " nodes (aliases expanding?)");
    }
    if (node.IsSequence()) {
      for (const auto& item : node) Visit(item);
      return;
    }
    std::map<std::string, int> lines;
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        const std::string& key = kv.first.Scalar();
        const int line = YamlLine(kv.first, 0);
        const auto [it, fresh] = lines.emplace(key, line);
        if (!fresh) {
          throw ConfigError(file_, line,
                            "duplicated key '" + key + "' (lines " + std::to_string(it->second) +
                                " and " + std::to_string(line) + "): give each key once");
        }
        if (kv.second.IsNull() && !HasColon(kv.first)) {
          throw ConfigError(file_, line,
                            "key '" + key + "' has no ':' (a truncated file?); write '" + key +
                                ":' for an empty value");
        }
      } else {
        Visit(kv.first);
      }
      Visit(kv.second);
    }
  }

 private:
  // Whether the key's text in the file is followed by its ':' (yaml-cpp reads a lone `key` at
  // the end of a mapping as `key: null`). When the mark does not point at the key's text (a
  // quoted key, or characters the marks count differently), the key is given the benefit.
  bool HasColon(const YAML::Node& key) const {
    const auto pos = key.Mark().pos;
    const std::string& name = key.Scalar();
    if (pos < 0 || static_cast<size_t>(pos) + name.size() > text_.size() ||
        text_.compare(static_cast<size_t>(pos), name.size(), name) != 0) {
      return true;
    }
    size_t i = static_cast<size_t>(pos) + name.size();
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t')) ++i;
    return i < text_.size() && text_[i] == ':';
  }

  const std::string& text_;
  const std::string& file_;
  std::set<int> seen_;
  size_t visited_ = 0;
};

// yaml-cpp 0.7 never returns from a ',' at the start of a line outside any [ ] or { } (a
// document ", x" loops forever; found by tests/fuzz): such a line is refused before it parses.
// Quotes and comments are skipped; a quote opens only where a scalar can start.
int StrayFlowEntryLine(const std::string& text) {
  int line = 1, depth = 0;
  bool line_start = true;
  char quote = 0, prev = '\n';
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = true;
      prev = c;
      if (quote == 0) continue;
    }
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      prev = c;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      prev = c;
      continue;
    }
    if (line_start && c == ',' && depth == 0) return line;
    line_start = false;
    if (c == '#' && (prev == ' ' || prev == '\t' || prev == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    const bool scalar_start = prev == ' ' || prev == '\t' || prev == '\n' || prev == '[' ||
                              prev == '{' || prev == ',' || prev == ':';
    if ((c == '"' || c == '\'') && scalar_start) {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    prev = c;
  }
  return 0;
}

}  // namespace

int YamlLine(const YAML::Node& node, int fallback) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

void CheckInputFile(const std::string& path, const std::string& what, size_t max_bytes) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path, 0, "cannot open file (" + what + ")");
  if (S_ISDIR(st.st_mode)) throw ConfigError(path, 0, "is a directory, not a " + what);
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(path, 0, "is not a regular file (a device or a pipe), not a " + what);
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw ConfigError(path, 0,
                      "is " + std::to_string(st.st_size) + " bytes; the largest " + what +
                          " read is " + std::to_string(max_bytes) + " bytes");
  }
}

std::string ReadInputFile(const std::string& path, const std::string& what, size_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "cannot open the " + what);
  // The size stat gave, plus one byte to see a file that grew while it is read (never the
  // limit itself: a 64 MiB buffer per small file cost more than the parsing).
  in.seekg(0, std::ios::end);
  const auto size = static_cast<size_t>(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0);
  std::string text(std::min(size, max_bytes) + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes || text.size() > size) {
    throw ConfigError(path, 0,
                      "changed while it was read (or grew past the largest " + what + " read, " +
                          std::to_string(max_bytes) + " bytes)");
  }
  return text;
}

YAML::Node LoadYamlDocument(const std::string& text, const std::string& file) {
  if (const int line = StrayFlowEntryLine(text)) {
    throw ConfigError(file, line, "malformed YAML: a ',' outside any [ ] or { }");
  }
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file, e.mark.line + 1, "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, 0, std::string("malformed YAML: ") + e.what());
  }
  if (docs.empty()) throw ConfigError(file, 0, "no YAML document in the file");
  if (docs.size() > 1) {
    throw ConfigError(file, YamlLine(docs[1], 0),
                      "a second YAML document: a file holds one (remove the '---' and what "
                      "follows, or merge them)");
  }
  TreeCheck(text, file).Visit(docs[0]);
  return docs[0];
}

}  // namespace planbench::maps
