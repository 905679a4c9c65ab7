#pragma once
/// The method registry: every planner and learner by name, built with `key=value` options.

#include <memory>
#include <string>
#include <vector>

#include "method/method.h"

namespace planbench::bench {

/// All methods, planners first, in a stable order.
const std::vector<method::MethodInfo>& AllMethods();

/// The registry's entry for `name`; null for a name it does not know.
const method::MethodInfo* FindMethod(const std::string& name);

/// The time limit of a run of `method` whose budget gives none: its MethodInfo's
/// default_time_limit_s (Budget's default for a name the registry does not know). `plan`, `run`
/// and `movingai` resolve an unset limit here alone, and the record says so (time_limit_source).
double DefaultTimeLimit(const std::string& method);

/// Builds a method by name, applies `key=value` settings and validates the combination
/// (Method::Validate). On a bad name, option or combination returns null and sets `error` to
/// a message that starts with the method's name and lists the valid names or parameters.
std::unique_ptr<method::Method> MakeMethod(const std::string& name,
                                           const std::vector<std::string>& settings,
                                           std::string* error);

}  // namespace planbench::bench
