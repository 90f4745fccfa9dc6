#pragma once
// How fast a long job goes and how long it has left, from the units done so far and the time
// taken: the command line's progress line and the designer's first-start panel say the same.

#include <optional>
#include <string>

namespace mensura {

struct ProgressEstimate {
  double perSecond = 0;              // units done per second so far
  std::optional<double> secondsLeft; // unset once done, or when no total is known
};

// done, total: in, units so far and of all (total <= 0: unknown); seconds: in, time taken
// since `doneAtStart` units were done (the first report, which may come after some work).
// Nothing before a unit is done in that time, nor from less than a tenth of a second.
std::optional<ProgressEstimate> estimateProgress(long done, long total, double seconds,
                                                 long doneAtStart = 0);

// "0.4 s", "12 s", "3 min 05 s", "2 h 01 min".
std::string formatDuration(double seconds);

} // namespace mensura
