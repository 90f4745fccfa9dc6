#include "core/common/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace mensura {

void parallelFor(int count, const std::function<void(int)>& work, const ParallelOptions& options) {
  if (count <= 0) {
    if (options.progress) options.progress(0, 0);
    return;
  }
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int wanted = std::clamp(options.threads > 0 ? options.threads : hardware, 1, count);

  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
  std::atomic<int> next{0};
  std::atomic<int> firstFailure{count};
  std::atomic<bool> stop{false}; // the progress callback failed
  std::mutex mutex;
  std::condition_variable changed;
  int done = 0;    // guarded by mutex
  int running = 0; // workers not yet finished; guarded by mutex

  const auto runTasks = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= count || stop.load() || options.cancel.isCancelled() ||
          (options.skipAfterFailure && i > firstFailure.load()))
        break;
      try {
        work(i);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
        int expected = firstFailure.load();
        while (i < expected && !firstFailure.compare_exchange_weak(expected, i)) {
        }
      }
      {
        const std::lock_guard lock(mutex);
        ++done;
      }
      changed.notify_one();
    }
    {
      const std::lock_guard lock(mutex);
      --running;
    }
    changed.notify_one();
  };

  std::vector<std::jthread> pool; // joined when it goes out of scope, an exception included
  pool.reserve(static_cast<std::size_t>(wanted));
  for (int t = 0; t < wanted; ++t) {
    {
      const std::lock_guard lock(mutex);
      ++running;
    }
    try {
      pool.emplace_back(runTasks);
    } catch (const std::system_error&) { // the system gives no more threads
      const std::lock_guard lock(mutex);
      --running;
      break;
    }
  }

  // The calling thread reports progress; without a worker it runs the tasks itself and tells
  // the progress once, at the end.
  std::exception_ptr progressError;
  if (pool.empty()) {
    running = 1;
    runTasks();
    if (options.progress) {
      try {
        options.progress(done, count);
      } catch (...) {
        progressError = std::current_exception();
      }
    }
  } else {
    std::unique_lock lock(mutex);
    int reported = 0;
    for (;;) {
      changed.wait(lock, [&] { return running == 0 || done != reported; });
      if (done != reported) {
        reported = done;
        if (options.progress && !progressError) {
          lock.unlock();
          try {
            options.progress(reported, count);
          } catch (...) {
            progressError = std::current_exception();
            stop = true;
          }
          lock.lock();
        }
        continue;
      }
      if (running == 0) break;
    }
  }
  pool.clear(); // joins

  if (progressError) std::rethrow_exception(progressError);
  if (const int failed = firstFailure.load(); failed < count)
    std::rethrow_exception(errors[static_cast<std::size_t>(failed)]);
  if (options.cancel.isCancelled()) throw Cancelled();
}

} // namespace mensura
