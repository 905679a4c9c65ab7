#include "geometry/params.h"

#include <cmath>
#include <sstream>

namespace planbench::geometry {
namespace {
// Shortest of 15 or 17 significant digits that reads back as the same double.
std::string FormatDouble(double v) {
  for (int precision : {15, 17}) {
    std::ostringstream ss;
    ss.precision(precision);
    ss << v;
    if (precision == 17 || std::stod(ss.str()) == v) return ss.str();
  }
  return "";
}
template <class T>
bool ParseWhole(const std::string& text, T* out) {
  std::istringstream ss(text);
  T v;
  if (!(ss >> v) || !ss.eof()) return false;
  *out = v;
  return true;
}
}  // namespace

void ParamSet::Declare(const std::string& name, double* value, const std::string& description,
                       std::function<std::string(double)> check) {
  entries_[name] = {description,
                    [=](const std::string& text) -> std::string {
                      double v;
                      if (!ParseWhole(text, &v) || !std::isfinite(v))
                        return "expects a finite number";
                      if (check) {
                        const std::string bad = check(v);
                        if (!bad.empty()) return bad;
                      }
                      *value = v;
                      return "";
                    },
                    [=] { return FormatDouble(*value); }};
}

void ParamSet::Declare(const std::string& name, int* value, const std::string& description,
                       std::function<std::string(int)> check) {
  entries_[name] = {description,
                    [=](const std::string& text) -> std::string {
                      int v;
                      if (!ParseWhole(text, &v)) return "expects an integer";
                      if (check) {
                        const std::string bad = check(v);
                        if (!bad.empty()) return bad;
                      }
                      *value = v;
                      return "";
                    },
                    [=] { return std::to_string(*value); }};
}

void ParamSet::Declare(const std::string& name, long* value, const std::string& description,
                       std::function<std::string(long)> check) {
  entries_[name] = {description,
                    [=](const std::string& text) -> std::string {
                      long v;
                      if (!ParseWhole(text, &v)) return "expects an integer";
                      if (check) {
                        const std::string bad = check(v);
                        if (!bad.empty()) return bad;
                      }
                      *value = v;
                      return "";
                    },
                    [=] { return std::to_string(*value); }};
}

void ParamSet::Declare(const std::string& name, bool* value, const std::string& description) {
  entries_[name] = {description,
                    [=](const std::string& text) -> std::string {
                      if (text == "1" || text == "true" || text == "on" || text == "yes") {
                        *value = true;
                      } else if (text == "0" || text == "false" || text == "off" || text == "no") {
                        *value = false;
                      } else {
                        return "expects on/off (true/false, 1/0)";
                      }
                      return "";
                    },
                    [=] { return std::string(*value ? "on" : "off"); }};
}

void ParamSet::Declare(const std::string& name, std::string* value, const std::string& description,
                       std::vector<std::string> choices) {
  entries_[name] = {description,
                    [=](const std::string& text) -> std::string {
                      if (!choices.empty()) {
                        bool ok = false;
                        for (const auto& c : choices) ok = ok || c == text;
                        if (!ok) {
                          std::string list;
                          for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
                          return "expects one of: " + list;
                        }
                      }
                      *value = text;
                      return "";
                    },
                    [=] { return *value; }};
}

std::string ParamSet::Set(const std::string& name, const std::string& text) {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    return "unknown parameter '" + name + "' (valid: " + Names() + ")";
  }
  const std::string bad = it->second.set(text);
  return bad.empty() ? "" : "parameter '" + name + "' " + bad + ", not '" + text + "'";
}

std::map<std::string, std::string> ParamSet::Values() const {
  std::map<std::string, std::string> out;
  for (const auto& [name, e] : entries_) out[name] = e.get();
  return out;
}

std::string ParamSet::Describe() const {
  std::ostringstream ss;
  for (const auto& [name, e] : entries_)
    ss << "  " << name << " = " << e.get() << "  " << e.description << "\n";
  return ss.str();
}

std::string ParamSet::Names() const {
  std::string out;
  for (const auto& [name, e] : entries_) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

}  // namespace planbench::geometry
