#include "bench/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace planbench::bench {

std::string FormatClock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

Progress::Progress(ProgressStyle style, int total, int jobs)
    : total_(total), jobs_(std::max(1, jobs)) {
  style_ = style == ProgressStyle::kAuto
               ? (::isatty(STDERR_FILENO) ? ProgressStyle::kBar : ProgressStyle::kLines)
               : style;
}

void Progress::Start(const std::vector<std::string>& remaining_labels) {
  remaining_ = remaining_labels;
  Draw();
}

void Progress::Finished(const std::string& label, const std::string& scene, uint64_t seed,
                        const std::string& status, bool solved, double seconds) {
  ++done_;
  if (status == "crash" || status == "timeout") ++failures_;
  if (!solved) ++unsolved_;
  auto& d = durations_[label];
  d.first += seconds;
  d.second += 1;
  const auto it = std::find(remaining_.begin(), remaining_.end(), label);
  if (it != remaining_.end()) remaining_.erase(it);
  if (style_ == ProgressStyle::kLines) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g s", seconds);
    std::cerr << "[" << done_ << "/" << total_ << "] " << label << " on " << scene << " seed "
              << seed << ": " << status << (solved ? ", solved" : "") << ", " << buf << " | "
              << failures_ << " failed | elapsed " << FormatClock(Elapsed()) << " | ETA "
              << FormatClock(Eta()) << "\n";
  } else {
    Draw();
  }
}

void Progress::Tick() {
  if (style_ == ProgressStyle::kBar) Draw();
}

void Progress::End() {
  if (style_ == ProgressStyle::kBar) std::cerr << "\n";
}

double Progress::Elapsed() const { return method::SecondsSince(start_); }

double Progress::Eta() const {
  if (remaining_.empty()) return 0.0;
  double total = 0.0;
  int n = 0;
  for (const auto& [label, d] : durations_) {
    total += d.first;
    n += d.second;
  }
  if (n == 0) return -1.0;
  const double overall = total / n;
  double eta = 0.0;
  for (const auto& label : remaining_) {
    const auto it = durations_.find(label);
    eta += it == durations_.end() ? overall : it->second.first / it->second.second;
  }
  return eta / jobs_;
}

void Progress::Draw() {
  if (style_ != ProgressStyle::kBar) return;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '-');
  std::cerr << "\r[" << bar << "] " << done_ << "/" << total_ << " runs, " << failures_
            << " failed, " << unsolved_ << " unsolved, elapsed " << FormatClock(Elapsed())
            << ", ETA " << FormatClock(Eta()) << "\033[K" << std::flush;
}

}  // namespace planbench::bench
