#include "bench/registry.h"

#include "bench/test_methods.h"
#include "learners/registry.h"
#include "planners/registry.h"

namespace planbench::bench {

const std::vector<method::MethodInfo>& AllMethods() {
  static const std::vector<method::MethodInfo> all = [] {
    auto methods = planners::PlannerMethods();
    for (auto& m : learners::LearnerMethods()) methods.push_back(m);
    if (TestMethodsEnabled()) {
      for (auto& m : TestMethods()) methods.push_back(m);
    }
    return methods;
  }();
  return all;
}

const method::MethodInfo* FindMethod(const std::string& name) {
  for (const auto& info : AllMethods()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

double DefaultTimeLimit(const std::string& method) {
  const method::MethodInfo* info = FindMethod(method);
  return info ? info->default_time_limit_s : method::Budget().time_limit_s;
}

std::unique_ptr<method::Method> MakeMethod(const std::string& name,
                                           const std::vector<std::string>& settings,
                                           std::string* error) {
  for (const auto& info : AllMethods()) {
    if (info.name != name) continue;
    auto method = info.make();
    for (const auto& kv : settings) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) {
        *error = "--set expects key=value, not '" + kv + "' (parameters of " + name + ": " +
                 method->params().Names() + ")";
        return nullptr;
      }
      const std::string bad = method->params().Set(kv.substr(0, eq), kv.substr(eq + 1));
      if (!bad.empty()) {
        *error = name + ": " + bad;
        return nullptr;
      }
    }
    const std::string invalid = method->Validate();
    if (!invalid.empty()) {
      *error = name + ": " + invalid;
      return nullptr;
    }
    return method;
  }
  std::string names;
  std::vector<std::string> valid;
  for (const auto& info : AllMethods()) {
    names += (names.empty() ? "" : ", ") + info.name;
    valid.push_back(info.name);
  }
  const std::string nearest = method::NearestName(name, valid);
  *error = "unknown method '" + name + "'" +
           (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
           " (valid: " + (names.empty() ? "none yet" : names) + ")";
  return nullptr;
}

}  // namespace planbench::bench
