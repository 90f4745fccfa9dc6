#include "core/common/ThreadCpuTime.h"

#include <ctime>

namespace mensura {

double threadCpuMilliseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

} // namespace mensura
