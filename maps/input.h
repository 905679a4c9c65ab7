#pragma once
/// What every reader of an input file shares (scenes, experiments, ROS and MovingAI maps, saved
/// policies): the file is a regular file of bounded size, read whole before it is parsed, and a
/// YAML file is one document with no duplicated key and no key without its colon. Every refusal
/// is a method::ConfigError naming the file (and the line where there is one).

#include <cstddef>
#include <string>

namespace YAML {
class Node;
}

namespace planbench::maps {

/// The largest input file the suite reads: 64 MiB (a 4096 x 4096 MovingAI map is 16 MiB).
constexpr size_t kMaxInputFileBytes = size_t{64} << 20;

/// The largest occupancy grid read (MovingAI map, ROS image): 16,777,216 cells, 4096 x 4096.
constexpr long kMaxMapCells = 1L << 24;

/// Refuses what is not a readable regular file of at most `max_bytes` (a directory, a device such
/// as /dev/zero, a FIFO) before anything reads it: a device would never end. `what` names the
/// kind of file in the message ("scene file", "PGM image").
void CheckInputFile(const std::string& path, const std::string& what,
                    size_t max_bytes = kMaxInputFileBytes);

/// The whole content of `path` after CheckInputFile.
std::string ReadInputFile(const std::string& path, const std::string& what,
                          size_t max_bytes = kMaxInputFileBytes);

/// Parses `text` (from `file`) as exactly one YAML document and checks the whole tree: a
/// duplicated key in a mapping is refused naming both lines (yaml-cpp would keep one silently),
/// a key with no colon (a truncated file's last `obstacles`) is refused at its line, and so is a
/// second document. Throws method::ConfigError(file, line, ...).
YAML::Node LoadYamlDocument(const std::string& text, const std::string& file);

/// The 1-based line of a node from the parser's marks, or `fallback` when the node has none (a
/// missing key's node).
int YamlLine(const YAML::Node& node, int fallback);

}  // namespace planbench::maps
