#include "ProgressLine.h"

#include "core/common/ProgressEstimate.h"

#include <unistd.h>

#include <chrono>

namespace mensura::cli {
namespace {

constexpr double redrawSeconds = 0.1;

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

} // namespace

ProgressLine::ProgressLine(bool quiet)
    : ProgressLine(stderr, !quiet && isatty(STDERR_FILENO) == 1, steadySeconds) {}

ProgressLine::ProgressLine(std::FILE* out, bool enabled, std::function<double()> now)
    : out_(out), enabled_(enabled), now_(std::move(now)) {}

ProgressLine::~ProgressLine() { finish(); }

std::string ProgressLine::format(const std::string& step, long done, long total, double seconds,
                                 long doneAtStart) {
  std::string line = step;
  if (total > 0) line += "  " + std::to_string(done) + " / " + std::to_string(total);
  if (const std::optional<ProgressEstimate> estimate = estimateProgress(done, total, seconds, doneAtStart)) {
    char rate[32];
    std::snprintf(rate, sizeof rate, estimate->perSecond < 10 ? "  %.2f/s" : "  %.0f/s",
                  estimate->perSecond);
    line += rate;
    if (estimate->secondsLeft) line += "  " + formatDuration(*estimate->secondsLeft) + " left";
  }
  return line;
}

void ProgressLine::update(const std::string& step, long done, long total) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  const double now = now_();
  if (step != step_) {
    step_ = step;
    stepStart_ = now;
    stepStartDone_ = done;
    lastDraw_ = -1;
  }
  const bool last = total > 0 && done >= total;
  if (!last && lastDraw_ >= 0 && now - lastDraw_ < redrawSeconds) return;
  lastDraw_ = now;
  // \r back to the start, \033[K erases what a longer earlier text left.
  std::fprintf(out_, "\r%s\033[K", format(step, done, total, now - stepStart_, stepStartDone_).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressLine::finish() { end("\n"); }

void ProgressLine::clear() { end("\r\033[K"); }

void ProgressLine::end(const char* text) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  if (drawn_) {
    std::fputs(text, out_);
    std::fflush(out_);
  }
  drawn_ = false;
  step_.clear();
}

} // namespace mensura::cli
