#pragma once
// Helpers shared by the measurement tests: reproducible noise and a finite-difference check.

#include "core/measure/Linearisation.h"
#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"
#include "tests/support/CentralDifference.h"
#include "tests/support/SeededNoise.h"

#include <QtTest>

#include <functional>
#include <random>
#include <set>

namespace mensura::test {

// `vertices` with every coordinate moved by uniform noise in [-amplitude, amplitude]; a fixed
// seed so that failures reproduce. Breaks the ties of analytic shapes (equal paths, collinear
// slice points) so that combinatorics are locally constant.
inline Vertices perturbed(const Vertices& vertices, double amplitude, unsigned seed = 7) {
  const std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  return vertices + seededNoise(vertices.rows(), noise, seed);
}

// Compares `analytic` with central differences of `f` on the vertices it names, their
// one-ring neighbours, `alsoCheck` (e.g. the definition's landmarks, which must matter even when
// the gradient forgets them) and a few random vertices. Passes when
// |fd - analytic| <= relative * |analytic| over all those coordinates together.
inline void compareWithFiniteDifferences(const std::function<double(const Vertices&)>& f,
                                         const VertexGradient& analytic, const Vertices& at,
                                         const MeshTopology& topology,
                                         const std::vector<int>& alsoCheck, double relative = 1e-6,
                                         double step = 1e-5) {
  std::set<int> check(alsoCheck.begin(), alsoCheck.end());
  for (const auto& [v, g] : analytic) {
    check.insert(v);
    for (const int w : topology.neighbours(v))
      check.insert(w);
  }
  std::mt19937 rng(11);
  for (int i = 0; i < 10; ++i)
    check.insert(int(rng() % unsigned(at.rows())));

  std::map<int, Eigen::Vector3d> expected;
  for (const auto& [v, g] : analytic) {
    QVERIFY2(!expected.count(v), "the gradient names a vertex twice");
    expected[v] = g;
  }
  double errorSquared = 0, normSquared = 0;
  Vertices x = at;
  for (const int v : check)
    for (int c = 0; c < 3; ++c) {
      const double fd = centralDifference(f, x, v, c, step);
      const double an = expected.count(v) ? expected[v][c] : 0.0;
      errorSquared += (fd - an) * (fd - an);
      normSquared += an * an;
    }
  const double error = std::sqrt(errorSquared), norm = std::sqrt(normSquared);
  QVERIFY2(norm > 0, "the gradient is zero");
  QVERIFY2(
      error <= relative * norm,
      qPrintable(QString("|fd - analytic| = %1, |analytic| = %2, relative %3 (over %4 vertices)")
                     .arg(error)
                     .arg(norm)
                     .arg(error / norm)
                     .arg(check.size())));
}

} // namespace mensura::test
