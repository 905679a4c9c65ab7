#include "bench/record_file.h"

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "method/errors.h"

namespace planbench::bench {

using method::ConfigError;
using nlohmann::json;

RecordKey KeyOf(const json& r) {
  return {r.at("label").get<std::string>(), r.at("scene").get<std::string>(),
          r.at("seed").get<uint64_t>()};
}

std::vector<json> ReadRecordFile(const std::string& path, bool repair, std::string* warning) {
  std::vector<json> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // A record is written with its newline in one write: no newline means it was cut short.
      if (warning)
        *warning = path + ":" + std::to_string(line) + ": dropped an incomplete last record";
      if (repair && ::truncate(path.c_str(), static_cast<off_t>(pos)) != 0) {
        throw ConfigError(path, line, "cannot cut the incomplete last record");
      }
      break;
    }
    const std::string row = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      json r = json::parse(row);
      KeyOf(r);
      records.push_back(std::move(r));
    } catch (const json::exception& e) {
      throw ConfigError(path, line, std::string("malformed record: ") + e.what());
    }
  }
  return records;
}

results::ExperimentInfo ReadExperimentInfo(const std::string& dir) {
  const std::string path = dir + "/experiment.json";
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "cannot open file (is this the --out of a planbench run?)");
  try {
    return results::ExperimentInfoFromJson(json::parse(in));
  } catch (const std::exception& e) {
    throw ConfigError(path, 0, e.what());
  }
}

void MakeDirectory(const std::string& path) {
  std::string partial;
  std::stringstream parts(path);
  std::string part;
  if (!path.empty() && path[0] == '/') partial = "/";
  while (std::getline(parts, part, '/')) {
    if (part.empty()) continue;
    partial += part + "/";
    if (::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
      throw ConfigError(path, 0,
                        std::string("cannot create the directory: ") + std::strerror(errno));
    }
  }
}

bool WriteAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

void WriteFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw method::SystemError(path + ": cannot write the file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw method::SystemError(path + ": cannot write the file: " + std::strerror(errno));
}

}  // namespace planbench::bench
