#pragma once
/// The method registry: every planner and learner by name, built with `key=value` options.

#include <memory>
#include <string>
#include <vector>

#include "geometry/method.h"

namespace planbench::bench {

/// All methods, planners first, in a stable order.
const std::vector<geometry::MethodInfo>& AllMethods();

/// Builds a method by name, applies `key=value` settings and validates the combination
/// (Method::Validate). On a bad name, option or combination returns null and sets `error` to
/// a message that starts with the method's name and lists the valid names or parameters.
std::unique_ptr<geometry::Method> MakeMethod(const std::string& name,
                                             const std::vector<std::string>& settings,
                                             std::string* error);

}  // namespace planbench::bench
