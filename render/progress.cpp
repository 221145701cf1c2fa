#include "render/progress.h"

#include <unistd.h>

#include <cmath>

namespace liondance::render {

std::string format_duration(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "--:--";
  const long total = std::lround(seconds);
  const long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  char buffer[32];
  if (h > 0)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", h, m, s);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", m, s);
  return buffer;
}

double estimate_remaining(uint64_t done, uint64_t total, double elapsed_seconds) {
  if (done == 0) return -1;
  if (done >= total) return 0;
  return elapsed_seconds * double(total - done) / double(done);
}

bool is_terminal(std::FILE* stream) {
  return stream && isatty(fileno(stream)) == 1;
}

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressReporter::ProgressReporter(std::FILE* out, std::string label, bool terminal, Clock clock)
    : out_(out),
      label_(std::move(label)),
      terminal_(terminal),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      start_(clock_()) {}

ProgressReporter::ProgressReporter(std::FILE* out, std::string label)
    : ProgressReporter(out, std::move(label), is_terminal(out)) {}

void ProgressReporter::update(uint64_t done, uint64_t total) {
  done_ = done;
  total_ = total;
  const double elapsed = clock_() - start_;
  const double fraction = total > 0 ? double(done) / double(total) : 1.0;
  const std::string eta = format_duration(estimate_remaining(done, total, elapsed));
  if (terminal_) {
    // Redraw the bar in place when a 40-column cell fills.
    constexpr int kBar = 40;
    const int filled = int(fraction * kBar);
    if (filled == last_width_) return;
    last_width_ = filled;
    std::fprintf(out_, "\r%s [%s%s] %3d%% ETA %s", label_.c_str(),
                 std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), ' ').c_str(), int(fraction * 100), eta.c_str());
    std::fflush(out_);
    return;
  }
  // Plain lines: one per 10% step.
  const int decile = int(fraction * 10);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(out_, "%s %3d%% (%llu/%llu samples) elapsed %s ETA %s\n", label_.c_str(),
               decile * 10, static_cast<unsigned long long>(done),
               static_cast<unsigned long long>(total), format_duration(elapsed).c_str(),
               eta.c_str());
  std::fflush(out_);
}

void ProgressReporter::finish() {
  if (finished_) return;
  finished_ = true;
  const double elapsed = clock_() - start_;
  std::fprintf(out_, "%s%s done in %s\n", terminal_ ? "\n" : "", label_.c_str(),
               format_duration(elapsed).c_str());
  std::fflush(out_);
}

}  // namespace liondance::render
