#pragma once
// Timing for `mensura-cli bench`: run a piece of work repeatedly and report the median, which
// is robust against the other core being busy. Benchmarks, not unit tests, measure speed.

#include "core/common/SampleQuantile.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace mensura::cli {

struct Timing {
  double medianMs = 0.0;
  double minMs = 0.0;
  double maxMs = 0.0;
  int repeats = 0;
};

// Runs `work` `repeats` times (after one untimed warm-up run) and returns the timing.
inline Timing timeRepeated(int repeats, const std::function<void()>& work) {
  work();
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(repeats));
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  const auto [least, most] = std::minmax_element(ms.begin(), ms.end());
  return {sampleMedian(ms), *least, *most, repeats};
}

} // namespace mensura::cli
