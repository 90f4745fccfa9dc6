#pragma once
// Reproducible random vertex offsets: a fixed seed, so that a failing test fails again.

#include "core/mesh/TriangleMesh.h"

#include <random>

namespace mensura::test {

// rows x 3 independent draws of `distribution` (e.g. std::normal_distribution<double>).
// rows, seed: in. distribution: in, copied.
template <class Distribution>
Vertices seededNoise(Eigen::Index rows, Distribution distribution, unsigned seed) {
  std::mt19937 rng(seed);
  Vertices noise(rows, 3);
  for (Eigen::Index i = 0; i < noise.size(); ++i)
    noise.data()[i] = distribution(rng);
  return noise;
}

} // namespace mensura::test
