#pragma once
// A small, fixed random generator, so that a seed gives the same population on every platform
// and standard library (std::normal_distribution is implementation-defined). xoshiro256**
// (Blackman & Vigna, public domain), seeded through SplitMix64; normals by the Marsaglia polar
// method, which needs only log and sqrt.

#include <cstdint>

namespace mensura::makehuman {

class Random {
public:
  explicit Random(std::uint64_t seed);

  std::uint64_t nextU64();
  double uniform();                     // in [0, 1), 53 random bits
  double uniform(double lo, double hi); // in [lo, hi)
  double normal();                      // mean 0, SD 1
  double normal(double mean, double sd);
  // Normal, redrawn until it falls in [lo, hi] (at most 64 tries, then clamped).
  double truncatedNormal(double mean, double sd, double lo, double hi);

private:
  std::uint64_t s_[4];
  bool hasSpare_ = false;
  double spare_ = 0.0;
};

} // namespace mensura::makehuman
