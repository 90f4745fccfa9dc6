#include "core/common/ProgressEstimate.h"

#include <cmath>
#include <cstdio>

namespace mensura {

std::optional<ProgressEstimate> estimateProgress(long done, long total, double seconds,
                                                 long doneAtStart) {
  if (done <= doneAtStart || !(seconds >= 0.1)) return std::nullopt;
  ProgressEstimate estimate;
  estimate.perSecond = double(done - doneAtStart) / seconds;
  if (total > 0 && done < total) estimate.secondsLeft = double(total - done) / estimate.perSecond;
  return estimate;
}

std::string formatDuration(double seconds) {
  char text[48];
  if (seconds < 9.95) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 59.5) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 3599.5) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

} // namespace mensura
