#pragma once
// One task per index over the cores, for work whose items are independent (subjects, rows,
// inputs). The one thread pool of Mensura: loading, writing and training sets, evaluation,
// batch prediction.

#include "core/common/Cancellation.h"

#include <functional>

namespace mensura {

struct ParallelOptions {
  int threads = 0; // at most this many threads run tasks; 0: one per core
  // Called on the calling thread, never concurrently, after the count of finished tasks
  // changed (changes close together may be reported once): progress(done, count); for
  // count = 0 once, (0, 0). An exception it throws stops the tasks not yet started and is
  // rethrown.
  std::function<void(int done, int count)> progress;
  CancellationToken cancel; // once cancelled no task starts; parallelFor then throws Cancelled
  bool skipAfterFailure = false; // no task after the lowest failed index starts (else all run)
};

// Runs work(i) for i in [0, count). Afterwards the exception of the lowest failing index is
// rethrown, so the error does not depend on timing. When the system refuses threads the tasks
// run on the threads it gave, or on the calling thread.
// count: in. work: in, called concurrently. options: in.
void parallelFor(int count, const std::function<void(int)>& work, const ParallelOptions& options);

// The same with only a thread count, every task run, no progress.
inline void parallelFor(int count, int threads, const std::function<void(int)>& work) {
  ParallelOptions options;
  options.threads = threads;
  parallelFor(count, work, options);
}

} // namespace mensura
