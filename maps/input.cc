#include "maps/input.h"

#include <sys/stat.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "method/errors.h"

namespace planbench::maps {
namespace {

using method::ConfigError;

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

// Watches the documents of a stream for what yaml-cpp 0.7 cannot parse: a token its parser
// matches to no node (a ',' outside any [ ] or { }: after a quoted scalar, a flow collection,
// an anchor or a tag, or at a line's start) becomes an empty document that consumes nothing, and
// YAML::LoadAll then returns endless empty documents (a hang that fills the memory; upstream
// yaml-cpp issue 1040, fixed after 0.7 by PR 1319). Reading at most two documents, and looking
// at where the second one starts, refuses that input and a true second document alike.
class DocumentWatch : public YAML::EventHandler {
 public:
  /// The mark of the document's first node, and whether that node is an empty one that starts
  /// where its document does: the parser consumed no token (its ',' is still there).
  YAML::Mark node_mark;
  bool consumed_nothing = false;
  /// Where the last document started (its '---' when it has one).
  YAML::Mark doc_mark;

  void OnDocumentStart(const YAML::Mark& mark) override {
    doc_mark = mark;
    first_node_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    if (first_node_) consumed_nothing = mark.pos == doc_mark.pos;
    Node(mark);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& mark) {
    if (!first_node_) return;
    first_node_ = false;
    node_mark = mark;
  }

  bool first_node_ = false;
};

// Whether the document that yaml-cpp starts at byte `pos` was opened by a '---' or follows a
// '...' (comment lines between): a true second document. yaml-cpp 0.7 also starts one at a
// second node after the first (`"a" "b"`), which is malformed YAML instead.
bool ExplicitDocumentStart(const std::string& text, size_t pos) {
  if (pos > text.size()) return false;
  if (text.compare(pos, 3, "---") == 0) return true;
  size_t end = pos;
  while (true) {
    const size_t nl = end == 0 ? std::string::npos : text.rfind('\n', end - 1);
    const size_t begin = nl == std::string::npos ? 0 : nl + 1;
    const size_t first = text.find_first_not_of(" \t\r", begin);
    if (first < end && text[first] != '#') return text.compare(first, 3, "...") == 0;
    if (begin == 0) return false;
    end = begin - 1;
  }
}

// Refuses a file with a second document, or with the ',' that makes yaml-cpp 0.7 loop (see
// DocumentWatch), at its line, before YAML::Load builds the tree. Parse errors of the first
// two documents surface here as yaml-cpp reports them.
void CheckOneDocument(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentWatch watch;
  if (!parser.HandleNextDocument(watch)) throw ConfigError(file, 0, "no YAML document in the file");
  const bool first_empty = watch.consumed_nothing;
  if (!parser.HandleNextDocument(watch)) return;
  const int line = watch.node_mark.line + 1;
  if (first_empty || watch.consumed_nothing) {
    throw ConfigError(file, line, "malformed YAML: a ',' outside any [ ] or { }");
  }
  // yaml-cpp's marks count the bytes after a UTF-8 byte order mark.
  const size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  if (!ExplicitDocumentStart(text, bom + static_cast<size_t>(std::max(0, watch.doc_mark.pos)))) {
    throw ConfigError(file, line,
                      "malformed YAML: a second node after the file's top-level node (a missing "
                      "':', or a quote or bracket too many?)");
  }
  throw ConfigError(file, line,
                    "a second YAML document: a file holds one (remove the '---' and what "
                    "follows, or merge them)");
}

}  // namespace

int YamlLine(const YAML::Node& node, int fallback) {
  // A missing key of a const mapping is an invalid node, whose Mark() throws YAML::InvalidNode.
  if (!node.IsDefined()) return fallback;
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
  // A NUL is no character of a YAML file; yaml-cpp would read a leading one as UTF-16 or UTF-32
  // and then count its marks in characters, not in this text's bytes.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw ConfigError(
        file, 1 + static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n')),
        "a NUL byte at byte offset " + std::to_string(nul) + ": not a YAML text file (UTF-8)");
  }
  YAML::Node doc;
  try {
    CheckOneDocument(text, file);
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file, e.mark.line + 1, "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, 0, std::string("malformed YAML: ") + e.what());
  }
  TreeCheck(text, file).Visit(doc);
  return doc;
}

}  // namespace planbench::maps
