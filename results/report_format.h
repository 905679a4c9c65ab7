#pragma once
/// The report's formatting, shared by its sections (results/report/): numbers for a reader and
/// for a CSV, Markdown tables and CSV files. One place for each format, so that a cell reads the
/// same in every table of DIR/report.md.

#include <fstream>
#include <string>
#include <vector>

#include "results/run.h"
#include "results/stats.h"

namespace planbench::results::report {

/// Four significant digits, no exponent for the magnitudes a report shows.
std::string Fmt(double v);
/// A relative change as "+12.3%"; from +900% on as the ratio it is ("8828x"), since nobody
/// reads "+882743.6%".
std::string Percent(double fraction);
/// A change with its interval in one format: all three as ratios when one of them is past
/// the size where Percent switches, so that no interval reads "[+463.3%, 19.32x]".
std::string ChangeText(double estimate, const Interval& ci);
/// A ratio of medians as "0.091x".
std::string Ratio(double r);
/// A p-value with four decimals, "<0.0001" below them.
std::string PValue(double p);
/// A number for a CSV field: ten significant digits, "" when not finite.
std::string Num(double v);
/// "mean [low, high]", with "(values/runs)" when some runs had no value; "-" without values.
std::string Cell(const Summary& s);
/// "median [q1, q3] (n)" of some values; "-" for none.
std::string MedianCell(std::vector<double> v);
/// A metric's title with its unit: "path length, world units".
std::string MetricTitle(const MetricInfo& m);

/// A Markdown table.
std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows);

/// A CSV file, fields quoted when they need it (RFC 4180). Throws std::runtime_error when the
/// file cannot be written.
class Csv {
 public:
  /// Creates `path` and writes `header` as its first row.
  Csv(const std::string& path, const std::vector<std::string>& header);
  /// Writes one row.
  void Row(const std::vector<std::string>& fields);

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace planbench::results::report
