// A progress line printed at most every `interval` seconds of wall time.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace bubblebed {

class Progress {
 public:
  explicit Progress(std::ostream& out, double interval_s = 2.0)
      : out_(out), interval_(interval_s), start_(Clock::now()), last_(start_) {}

  // Seconds of wall time since construction.
  double elapsed() const { return seconds(Clock::now() - start_); }
  // True (and the clock reset) if a line is due.
  bool due() {
    const auto now = Clock::now();
    if (seconds(now - last_) < interval_) return false;
    last_ = now;
    return true;
  }
  void print(const std::string& line) { out_ << line << std::endl; }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  std::ostream& out_;
  double interval_;
  Clock::time_point start_, last_;
};

}  // namespace bubblebed
