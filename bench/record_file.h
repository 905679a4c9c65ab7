#pragma once
/// The files of a run directory (CONTRACTS.md): DIR/records.jsonl, one record a line, and
/// DIR/experiment.json, the resolved experiment; and the helpers that write them.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "results/experiment_info.h"

namespace planbench::bench {

/// A record's identity in records.jsonl: (label, scene, seed).
using RecordKey = std::tuple<std::string, std::string, uint64_t>;

/// The key of a record; throws nlohmann::json::exception when a field is missing or mistyped.
RecordKey KeyOf(const nlohmann::json& record);

/// Reads every record of a records.jsonl file, in file order. A final line without its newline
/// (a write cut short by a kill) is dropped, and with `repair` cut from the file; any other
/// malformed line is a method::ConfigError naming the line.
std::vector<nlohmann::json> ReadRecordFile(const std::string& path, bool repair,
                                           std::string* warning);

/// Reads DIR/experiment.json, written by the runner. Throws method::ConfigError.
results::ExperimentInfo ReadExperimentInfo(const std::string& dir);

/// Creates `path` and its parents (mkdir -p); throws method::ConfigError naming it.
void MakeDirectory(const std::string& path);

/// Writes a whole buffer to `fd`, retrying short writes; false when a write fails.
bool WriteAll(int fd, const std::string& data);

/// Replaces the file `path` with `text` (written beside it, then renamed, so a reader never sees
/// half of it); throws method::SystemError.
void WriteFile(const std::string& path, const std::string& text);

}  // namespace planbench::bench
