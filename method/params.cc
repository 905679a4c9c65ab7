#include "method/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace planbench::method {
namespace {
template <class T>
bool ParseWhole(const std::string& text, T* out) {
  std::istringstream ss(text);
  T v;
  if (!(ss >> v) || !ss.eof()) return false;
  *out = v;
  return true;
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A parameter of type T read with ParseWhole and checked by `check`.
template <class T>
std::function<std::string(const std::string&)> NumberSetter(T* value, const char* expects,
                                                            std::function<std::string(T)> check) {
  return [=](const std::string& text) -> std::string {
    T v;
    if (!ParseWhole(text, &v)) return expects;
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) return expects;
    }
    if (check) {
      const std::string bad = check(v);
      if (!bad.empty()) return bad;
    }
    *value = v;
    return "";
  };
}
}  // namespace

std::string FormatNumber(double v) {
  for (int precision : {15, 17}) {
    std::ostringstream ss;
    ss.precision(precision);
    ss << v;
    if (precision == 17 || std::stod(ss.str()) == v) return ss.str();
  }
  return "";
}

std::function<std::string(double)> AtLeast(double lo) {
  return [lo](double v) { return v >= lo ? "" : "must be >= " + FormatNumber(lo); };
}
std::function<std::string(double)> Above(double lo) {
  return [lo](double v) { return v > lo ? "" : "must be > " + FormatNumber(lo); };
}
std::function<std::string(double)> Within(double lo, double hi) {
  return [lo, hi](double v) {
    return v >= lo && v <= hi ? ""
                              : "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
  };
}
std::function<std::string(double)> WithinOpen(double lo, double hi) {
  return [lo, hi](double v) {
    return v >= lo && v < hi ? ""
                             : "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + ")";
  };
}
std::function<std::string(int)> OneOf(int a, int b) {
  return [a, b](int v) {
    return v == a || v == b ? "" : "must be " + std::to_string(a) + " or " + std::to_string(b);
  };
}
std::function<std::string(int)> IntAtLeast(int lo) {
  return [lo](int v) { return v >= lo ? "" : "must be >= " + std::to_string(lo); };
}
std::function<std::string(int)> IntWithin(int lo, int hi) {
  return [lo, hi](int v) {
    return v >= lo && v <= hi
               ? ""
               : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}
std::function<std::string(long)> LongAtLeast(long lo) {
  return [lo](long v) { return v >= lo ? "" : "must be >= " + std::to_string(lo); };
}
std::function<std::string(long)> LongWithin(long lo, long hi) {
  return [lo, hi](long v) {
    return v >= lo && v <= hi
               ? ""
               : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}

std::string NearestName(const std::string& name, const std::vector<std::string>& valid) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const auto& v : valid) {
    const size_t d = EditDistance(name, v);
    if (d < best_distance) {
      best_distance = d;
      best = v;
    }
  }
  const size_t allowed = std::max<size_t>(1, name.size() / 3);
  return best_distance <= allowed ? best : "";
}

void ParamSet::DeclareText(const std::string& name, const std::string& description,
                           std::function<std::string(const std::string&)> set,
                           std::function<std::string()> get) {
  entries_[name] = {description, std::move(set), std::move(get)};
}

void ParamSet::Declare(const std::string& name, double* value, const std::string& description,
                       std::function<std::string(double)> check) {
  DeclareText(name, description, NumberSetter(value, "expects a finite number", check),
              [value] { return FormatNumber(*value); });
}

void ParamSet::Declare(const std::string& name, int* value, const std::string& description,
                       std::function<std::string(int)> check) {
  DeclareText(name, description, NumberSetter(value, "expects an integer", check),
              [value] { return std::to_string(*value); });
}

void ParamSet::Declare(const std::string& name, long* value, const std::string& description,
                       std::function<std::string(long)> check) {
  DeclareText(name, description, NumberSetter(value, "expects an integer", check),
              [value] { return std::to_string(*value); });
}

void ParamSet::Declare(const std::string& name, bool* value, const std::string& description) {
  DeclareChoice<bool>(name, value, description, {{"on", true}, {"off", false}});
  // Synonyms of on/off are accepted too; the record writes on/off.
  auto& e = entries_[name];
  e.set = [value](const std::string& text) -> std::string {
    if (text == "1" || text == "true" || text == "on" || text == "yes") {
      *value = true;
    } else if (text == "0" || text == "false" || text == "off" || text == "no") {
      *value = false;
    } else {
      return "expects on/off (true/false, 1/0)";
    }
    return "";
  };
}

void ParamSet::Declare(const std::string& name, std::string* value, const std::string& description,
                       std::vector<std::string> choices) {
  DeclareText(
      name, description,
      [value, choices](const std::string& text) -> std::string {
        if (!choices.empty() && std::find(choices.begin(), choices.end(), text) == choices.end())
          return ExpectsOneOf(choices);
        *value = text;
        return "";
      },
      [value] { return *value; });
}

std::string ParamSet::ExpectsOneOf(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& c : names) list += (list.empty() ? "" : ", ") + c;
  return "expects one of: " + list;
}

std::string ParamSet::Set(const std::string& name, const std::string& text) {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::vector<std::string> names;
    for (const auto& [n, e] : entries_) names.push_back(n);
    const std::string nearest = NearestName(name, names);
    return "unknown parameter '" + name + "'" +
           (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + " (valid: " + Names() +
           ")";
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

}  // namespace planbench::method
