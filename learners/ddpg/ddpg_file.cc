#include "learners/ddpg/ddpg_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "learners/nn/mlp.h"
#include "method/errors.h"

namespace planbench::learners {
namespace {

constexpr const char* kFormat = "planbench-ddpg/1";

// Parameters of an "a-b-...-z" shape; -1 when malformed.
long ParameterCount(const std::string& shape_text) {
  std::vector<int> sizes;
  std::string text = shape_text;
  for (char& c : text) {
    if (c == '-') c = ',';
  }
  if (!nn::ParseLayers(text, &sizes) || sizes.size() < 2) return -1;
  nn::MlpShape shape;
  shape.inputs = sizes.front();
  shape.outputs = sizes.back();
  shape.hidden.assign(sizes.begin() + 1, sizes.end() - 1);
  if (!shape.Validate().empty()) return -1;
  return shape.num_parameters();
}

void WriteVector(std::ostream& out, const char* name, const std::vector<float>& v) {
  out << name << " " << v.size() << "\n";
  char buf[32];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v[i]));
    out << buf << ((i + 1) % 8 == 0 || i + 1 == v.size() ? "\n" : " ");
  }
}

}  // namespace

void SaveDdpgFile(const std::string& path, const DdpgFile& file) {
  std::ofstream out(path);
  if (!out) throw method::SystemError("cannot write the policy file " + path);
  out << kFormat << "\n";
  out << "method " << file.method << "\n";
  out << "scene " << file.scene << "\n";
  out << "observation " << file.observation << "\n";
  out << "actor " << file.actor << "\n";
  out << "critic " << file.critic << "\n";
  out << "critics " << file.critics << "\n";
  for (const auto& [k, v] : file.settings) out << "setting " << k << " " << v << "\n";
  WriteVector(out, "actor_parameters", file.actor_parameters);
  WriteVector(out, "critic1_parameters", file.critic1_parameters);
  if (file.critics == 2) WriteVector(out, "critic2_parameters", file.critic2_parameters);
  out.flush();
  if (!out) throw method::SystemError("cannot write the policy file " + path);
}

DdpgFile LoadDdpgFile(const std::string& path, const DdpgFile& expected, bool header_only) {
  std::ifstream in(path);
  if (!in) throw method::ConfigError(path, 0, "cannot read the policy file");
  DdpgFile file;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) { throw method::ConfigError(path, line_no, what); };
  auto next_line = [&]() {
    if (!std::getline(in, line)) fail("unexpected end of file");
    ++line_no;
  };
  // "key value" with the key checked.
  auto field = [&](const std::string& key) {
    next_line();
    if (line.compare(0, key.size() + 1, key + " ") != 0 && line != key) {
      fail("expected '" + key + " ...', got '" + line.substr(0, 60) + "'");
    }
    return line.size() > key.size() ? line.substr(key.size() + 1) : std::string();
  };
  next_line();
  if (line != kFormat)
    fail("not a " + std::string(kFormat) + " file (first line '" + line.substr(0, 40) + "')");
  file.method = field("method");
  file.scene = field("scene");
  file.observation = field("observation");
  if (file.observation != expected.observation) {
    fail("the policy was trained on observations '" + file.observation + "', this run has '" +
         expected.observation + "'");
  }
  file.actor = field("actor");
  if (file.actor != expected.actor) {
    fail("the file's actor is " + file.actor + ", this run's is " + expected.actor);
  }
  file.critic = field("critic");
  if (file.critic != expected.critic) {
    fail("the file's critic is " + file.critic + ", this run's is " + expected.critic);
  }
  const std::string critics = field("critics");
  file.critics = critics == "2" ? 2 : critics == "1" ? 1 : 0;
  if (file.critics == 0) fail("critics must be 1 or 2, got '" + critics + "'");
  if (file.critics != expected.critics) {
    fail("the file has " + critics + " critic(s), this run has " +
         std::to_string(expected.critics) + " (twin_critics)");
  }
  if (header_only) return file;
  auto read_vector = [&](const std::string& name, const std::string& shape, std::vector<float>* v) {
    const std::string count_text = field(name);
    const long want = ParameterCount(shape);
    long count = -1;
    try {
      size_t used = 0;
      count = std::stol(count_text, &used);
      if (used != count_text.size()) count = -1;
    } catch (...) {
    }
    if (count != want) {
      fail(name + " says " + count_text + " values, the shape " + shape + " has " +
           std::to_string(want));
    }
    v->reserve(count);
    while (static_cast<long>(v->size()) < count) {
      next_line();
      std::istringstream ss(line);
      double x;
      while (ss >> x) v->push_back(static_cast<float>(x));
      if (!ss.eof()) fail("not a number in " + name);
      if (static_cast<long>(v->size()) > count) fail("too many values in " + name);
    }
  };
  while (true) {
    const std::streampos pos = in.tellg();
    std::string peek;
    if (!std::getline(in, peek)) fail("unexpected end of file");
    if (peek.compare(0, 8, "setting ") != 0) {
      in.seekg(pos);
      break;
    }
    ++line_no;
    const size_t sp = peek.find(' ', 8);
    file.settings[peek.substr(8, sp - 8)] = sp == std::string::npos ? "" : peek.substr(sp + 1);
  }
  read_vector("actor_parameters", file.actor, &file.actor_parameters);
  read_vector("critic1_parameters", file.critic, &file.critic1_parameters);
  if (file.critics == 2) read_vector("critic2_parameters", file.critic, &file.critic2_parameters);
  return file;
}

}  // namespace planbench::learners
