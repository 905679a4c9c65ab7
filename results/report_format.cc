#include "results/report_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace planbench::results::report {

std::string Fmt(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  const double a = std::abs(v);
  if (a >= 1e4 && a < 1e9) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else if (a != 0.0 && (a < 1e-4 || a >= 1e9)) {
    std::snprintf(buf, sizeof buf, "%.3e", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

std::string Percent(double fraction) {
  if (!std::isfinite(fraction)) return "nan";
  char buf[64];
  if (fraction >= 9.0) {
    std::snprintf(buf, sizeof buf, "%.4gx", 1.0 + fraction);
  } else {
    std::snprintf(buf, sizeof buf, "%+.1f%%", 100.0 * fraction);
  }
  return buf;
}

std::string ChangeText(double estimate, const Interval& ci) {
  const bool ratio = estimate >= 9.0 || ci.low >= 9.0 || ci.high >= 9.0;
  auto one = [ratio](double f) {
    if (!ratio || !std::isfinite(f)) return Percent(f);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4gx", 1.0 + f);
    return std::string(buf);
  };
  return one(estimate) + " [" + one(ci.low) + ", " + one(ci.high) + "]";
}

std::string Ratio(double r) {
  if (!std::isfinite(r)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3gx", r);
  return buf;
}

std::string PValue(double p) {
  if (!std::isfinite(p)) return "nan";
  if (p < 1e-4) return "<0.0001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Cell(const Summary& s) {
  if (s.values == 0) return s.runs == 0 ? "not run" : "- (0/" + std::to_string(s.runs) + ")";
  std::string cell = Fmt(s.mean);
  if (s.values > 1) cell += " [" + Fmt(s.ci.low) + ", " + Fmt(s.ci.high) + "]";
  if (s.missing > 0) cell += " (" + std::to_string(s.values) + "/" + std::to_string(s.runs) + ")";
  return cell;
}

std::string MetricTitle(const MetricInfo& m) {
  return std::string(m.title) + (m.unit[0] ? std::string(", ") + m.unit : std::string());
}

std::string MedianCell(std::vector<double> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  return Fmt(QuantileSorted(v, 0.5)) + " [" + Fmt(QuantileSorted(v, 0.25)) + ", " +
         Fmt(QuantileSorted(v, 0.75)) + "] (" + std::to_string(v.size()) + ")";
}

std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const auto& c : cells) {
      std::string escaped;
      for (char ch : c) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
      s += " " + escaped + " |";
    }
    return s + "\n";
  };
  std::string out = line(header);
  out += "|";
  for (size_t i = 0; i < header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows) out += line(r);
  return out + "\n";
}

Csv::Csv(const std::string& path, const std::vector<std::string>& header)
    : path_(path), out_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  Row(header);
}

void Csv::Row(const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      out_ << q << "\"";
    } else {
      out_ << f;
    }
    out_ << (i + 1 == fields.size() ? "\n" : ",");
  }
  if (!out_) throw std::runtime_error("cannot write " + path_);
}

}  // namespace planbench::results::report
