#include "core/common/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace mensura {

void parallelFor(int count, int threads, const std::function<void(int)>& work) {
  const int n = std::clamp(threads > 0 ? threads : int(std::thread::hardware_concurrency()), 1,
                           std::max(count, 1));
  std::vector<std::exception_ptr> errors(std::size_t(std::max(count, 0)));
  std::atomic<int> next{0};
  const auto loop = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        errors[std::size_t(i)] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < n; ++t)
      pool.emplace_back(loop);
    loop();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace mensura
