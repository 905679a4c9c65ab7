#pragma once
/// Named parameters of a method, after OMPL's declareParam: each is registered with a pointer
/// to its field in the method's Options struct (the one place its value and default live), a
/// description and a check, can be set from "key=value" text and lands in the run record.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace planbench::method {

/// The shortest text (15 or 17 significant digits) that reads back as the same double.
std::string FormatNumber(double v);

/// Checks for ParamSet::Declare: each returns "" or what the allowed values are, in words
/// that print the bounds as they were written ("must be in [0, 1]", "must be > 0").
std::function<std::string(double)> AtLeast(double lo);
std::function<std::string(double)> Above(double lo);
std::function<std::string(double)> Within(double lo, double hi);
/// lo <= v < hi.
std::function<std::string(double)> WithinOpen(double lo, double hi);
std::function<std::string(int)> OneOf(int a, int b);
std::function<std::string(int)> IntAtLeast(int lo);
std::function<std::string(int)> IntWithin(int lo, int hi);
std::function<std::string(long)> LongAtLeast(long lo);
std::function<std::string(long)> LongWithin(long lo, long hi);

/// The valid name nearest to `name` by edit distance, when it is close enough to be a likely
/// misspelling (at most a third of its letters, and at least one, differ); "" otherwise.
std::string NearestName(const std::string& name, const std::vector<std::string>& valid);

/// A method's parameters, by name. Values are held in the method's Options struct; this class
/// reads and writes them as text. It keeps pointers into that struct, so neither it nor its
/// owner may be copied.
class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(const ParamSet&) = delete;
  ParamSet& operator=(const ParamSet&) = delete;

  /// Registers a number parameter; `check` returns "" or why a value is bad.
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
  /// A parameter whose value is one of named constants (an enum), written by name.
  template <class E>
  void DeclareChoice(const std::string& name, E* value, const std::string& description,
                     std::vector<std::pair<std::string, E>> choices) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    DeclareText(
        name, description,
        [value, choices, names](const std::string& text) -> std::string {
          for (const auto& [n, v] : choices) {
            if (n == text) {
              *value = v;
              return "";
            }
          }
          return ExpectsOneOf(names);
        },
        [value, choices] {
          for (const auto& [n, v] : choices)
            if (v == *value) return n;
          return std::string("?");
        });
  }
  /// The general form: `set` parses text into the field (returning "" or why it cannot),
  /// `get` writes the field as text that `set` reads back.
  void DeclareText(const std::string& name, const std::string& description,
                   std::function<std::string(const std::string&)> set,
                   std::function<std::string()> get);

  /// Sets a parameter from text; returns "" or a message naming the parameter and the problem
  /// (an unknown name suggests the nearest one and lists the valid ones).
  std::string Set(const std::string& name, const std::string& text);
  /// Current values as text, by name.
  std::map<std::string, std::string> Values() const;
  /// Whether a parameter of that name exists.
  bool Has(const std::string& name) const { return entries_.count(name) != 0; }
  /// One line per parameter: name, current value, description.
  std::string Describe() const;
  /// Comma-separated names.
  std::string Names() const;

  /// "expects one of: a, b, c".
  static std::string ExpectsOneOf(const std::vector<std::string>& names);

 private:
  struct Entry {
    std::string description;
    std::function<std::string(const std::string&)> set;
    std::function<std::string()> get;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace planbench::method
