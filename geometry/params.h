#pragma once
/// Named parameters of a method, after OMPL's declareParam: each is registered with its storage,
/// a description and a check, can be set from "key=value" text and lands in the run record.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace planbench::geometry {

/// A method's parameters, by name. Values are held by the method; this class reads and writes
/// them as text.
class ParamSet {
 public:
  /// Registers a double parameter; `check` returns "" or why a value is bad.
  void Declare(const std::string& name, double* value, const std::string& description,
               std::function<std::string(double)> check = nullptr);
  void Declare(const std::string& name, int* value, const std::string& description,
               std::function<std::string(int)> check = nullptr);
  void Declare(const std::string& name, long* value, const std::string& description,
               std::function<std::string(long)> check = nullptr);
  void Declare(const std::string& name, bool* value, const std::string& description);
  /// A string parameter restricted to `choices` (empty: any string).
  void Declare(const std::string& name, std::string* value, const std::string& description,
               std::vector<std::string> choices = {});

  /// Sets a parameter from text; returns "" or a message naming the parameter and the problem
  /// (an unknown name lists the valid ones).
  std::string Set(const std::string& name, const std::string& text);
  /// Current values as text, by name.
  std::map<std::string, std::string> Values() const;
  /// Whether a parameter of that name exists.
  bool Has(const std::string& name) const { return entries_.count(name) != 0; }
  /// One line per parameter: name, current value, description.
  std::string Describe() const;
  /// Comma-separated names.
  std::string Names() const;

 private:
  struct Entry {
    std::string description;
    std::function<std::string(const std::string&)> set;
    std::function<std::string()> get;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace planbench::geometry
