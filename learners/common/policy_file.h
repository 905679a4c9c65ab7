#pragma once
/// What the saved policies of the lattice learners share (the Q-table, `planbench-qtable/1`, and
/// the Q-network, `planbench-qnet/1`): a text header, then the numbers.
///
///   FORMAT                       (the first line, e.g. planbench-qtable/1)
///   method q-learning
///   scene P1
///   shape NX NY HEADINGS ACTIONS STEP
///   KEY VALUE                    (the format's own keys, e.g. network 19-64-64-4)
///   setting KEY VALUE            (any number: the parameters it was trained with, for reading)
///   COUNT_KEY N                  (e.g. values N: the number of numbers that follow)
///   the N numbers, full precision
///
/// One reader and one writer, so that both formats refuse a malformed file the same way, with
/// the file and the line; a method's Validate() reads the header (ReadPolicyHeader) to refuse an
/// unreadable or malformed `policy=FILE` before anything runs.

#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace planbench::learners {

/// The lattice MDP a policy was trained on: what makes its rows and columns mean something. A
/// policy of another shape is refused by a run.
struct PolicyShape {
  int nx = 0, ny = 0;  ///< lattice points
  int headings = 1;
  int actions = 4;
  int step = 1;
  bool operator==(const PolicyShape& o) const {
    return nx == o.nx && ny == o.ny && headings == o.headings && actions == o.actions &&
           step == o.step;
  }
  bool operator!=(const PolicyShape& o) const { return !(*this == o); }
  long num_states() const { return static_cast<long>(nx) * ny * headings; }
  /// Entries of a Q-table of this shape.
  long size() const { return num_states() * actions; }
  /// "nx=40 ny=40 headings=1 actions=4 step=1".
  std::string ToString() const;
};

/// A policy format: its first line, its name in messages, its own header keys and the key of
/// the count line that ends the header.
struct PolicyFormat {
  std::string magic;                  ///< "planbench-qtable/1"
  std::string noun;                   ///< "Q-table": "not a Q-table: the first line must be ..."
  std::string count_key;              ///< "values"
  std::vector<std::string> keys;      ///< the format's own keys, in the order written
  std::vector<std::string> required;  ///< those of `keys` that must precede the count line
};

/// The header of a policy file.
struct PolicyHeader {
  std::string method;
  std::string scene;  ///< "" when the file says "-"
  PolicyShape shape;
  std::map<std::string, std::string> keys;      ///< the format's own keys, by name
  std::map<std::string, std::string> settings;  ///< the parameters it was trained with
  long count = 0;                               ///< the count line's N (> 0)
  int count_line = 0;  ///< the count line's number (the numbers start on the next line)
};

/// Opens `path` into `in` and reads its header; `line` is left at the header's last line.
/// Throws method::ConfigError(path, line, ...) when the file cannot be opened or its header is
/// missing or malformed.
PolicyHeader OpenPolicyFile(const std::string& path, const PolicyFormat& format, std::ifstream* in,
                            int* line);
/// A table's header (q-learning's, hrl-ddpg's high level): its `count` must be its shape's size,
/// or ConfigError at the count's line. Returns `h`.
const PolicyHeader& RequireTableSize(const std::string& path, const PolicyHeader& h);
/// The header of the file at `path` alone (what Validate() checks); throws as OpenPolicyFile.
PolicyHeader ReadPolicyHeader(const std::string& path, const PolicyFormat& format);

/// Reads the header's `count` numbers from `in` (after OpenPolicyFile), `per_line` a line when
/// > 0 (otherwise any number a line); each must be finite. Throws method::ConfigError with
/// the line on a malformed line or an early end of file.
template <class T>
std::vector<T> ReadPolicyNumbers(std::istream& in, const std::string& path,
                                 const PolicyHeader& header, int per_line, int* line);

/// Writes the header (keys of `format` in its order, from header.keys; settings whose key or
/// value would break the line format are left out), then `numbers`, `per_line` a line, each
/// written exactly. Throws method::ConfigError(path, 0, ...) when the file cannot be written.
template <class T>
void WritePolicyFile(const std::string& path, const PolicyFormat& format,
                     const PolicyHeader& header, const std::vector<T>& numbers, int per_line);

/// Refuses (method::ConfigError) a policy saved by another method than `method` ("" accepts
/// any): a DQN network read by q-learning would be numbers without meaning.
void CheckPolicyMethod(const std::string& path, const PolicyHeader& header,
                       const std::string& method);

/// What Validate() says of a `policy=FILE` parameter: "" when `path` is empty (no policy) or
/// `read` reads its header and it was saved by `method`; otherwise "policy: " and why, with the
/// file and the line.
std::string CheckPolicyParameter(const std::string& path,
                                 PolicyHeader (*read)(const std::string& path),
                                 const std::string& method);

/// "setting KEY VALUE" fields of a header from a method's parameters (ParamSet::Values), less
/// the ones that only say where files go (save, policy).
std::map<std::string, std::string> PolicySettings(std::map<std::string, std::string> values);

}  // namespace planbench::learners
