#pragma once
// One task per index over the cores, for work whose items are independent (subjects, inputs).

#include <functional>

namespace mensura {

// Runs work(i) for i in [0, count) on up to `threads` threads (0: one per core), the calling
// thread included. Every task runs; afterwards the exception of the lowest failing index is
// rethrown, so the error does not depend on timing.
// count: in, the number of tasks; threads: in; work: in, called concurrently from the threads.
void parallelFor(int count, int threads, const std::function<void(int)>& work);

} // namespace mensura
