#pragma once
// The one progress line of the long subcommands (synth, train, import-makehuman, predict --all,
// eval) on stderr: "subjects  120 / 200  4.1/s  20 s left", redrawn in place. Drawn only when
// stderr is a terminal (a log file or a pipe gets none of it) and not with --quiet. The core
// reports progress through callbacks, some from worker threads: update() may be called from any
// thread, and redraws at most ten times a second (and at the end of each step).

#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace mensura::cli {

class ProgressLine {
public:
  // Draws on stderr if it is a terminal and !quiet.
  explicit ProgressLine(bool quiet);
  // For tests: draws on `out` if `enabled`; `now` gives seconds from any fixed start.
  ProgressLine(std::FILE* out, bool enabled, std::function<double()> now);
  ~ProgressLine(); // finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }

  // step: in, what is being done ("subjects", "measuring"); a new step restarts the rate.
  // done, total: in, units done so far of all (total <= 0: no count is known yet).
  void update(const std::string& step, long done, long total);

  // Ends the line (a newline) if one was drawn; the next update starts a new one.
  void finish();
  // Erases the line instead, for a message that says the same on stdout.
  void clear();

  // The text of one line: step, count, rate and time left (core/common/ProgressEstimate.h).
  // seconds: in, since the step's first update, which said doneAtStart.
  static std::string format(const std::string& step, long done, long total, double seconds,
                            long doneAtStart = 0);

private:
  void end(const char* text);

  std::FILE* out_;
  bool enabled_;
  std::function<double()> now_;
  std::mutex mutex_;
  std::string step_;
  double stepStart_ = 0, lastDraw_ = -1;
  long stepStartDone_ = 0;
  bool drawn_ = false;
};

} // namespace mensura::cli
