#pragma once
// A progress reporter for renders: a redrawn bar with percentage and ETA on a terminal, plain
// lines (every 10%) otherwise, e.g. in farm logs. Feed it from a ProgressCallback.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace liondance::render {

// "1:02:03", "2:03" or "0:07" for a duration in seconds; "--:--" when unknown (< 0 or not finite).
std::string format_duration(double seconds);
// Seconds left at this rate: elapsed * (total - done) / done; negative when done is 0.
double estimate_remaining(uint64_t done, uint64_t total, double elapsed_seconds);
// True when `stream` is a terminal (isatty).
bool is_terminal(std::FILE* stream);

class ProgressReporter {
 public:
  using Clock = std::function<double()>;  // seconds since some fixed point
  // `terminal` chooses the bar (true) or plain lines (false); `clock` defaults to steady_clock.
  ProgressReporter(std::FILE* out, std::string label, bool terminal, Clock clock = {});
  // Defaults to is_terminal(out).
  ProgressReporter(std::FILE* out, std::string label);

  void update(uint64_t done, uint64_t total);
  // Final line with the total time (ends the bar's line on a terminal).
  void finish();

 private:
  std::FILE* out_;
  std::string label_;
  bool terminal_;
  Clock clock_;
  double start_;
  int last_decile_ = -1;
  int last_width_ = -1;
  uint64_t done_ = 0, total_ = 0;
  bool finished_ = false;
};

}  // namespace liondance::render
