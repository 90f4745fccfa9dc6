#pragma once
// Shared by the fit tests: a toy body mesh with one measurement of every kind, slightly
// perturbed so nothing is symmetric, and central finite differences.

#include "../model/ToyPopulation.h"
#include "core/measure/Measurer.h"
#include "tests/support/CentralDifference.h"
#include "tests/support/SeededNoise.h"

#include <functional>
#include <random>

namespace mensura::test {

struct MeasuredToy {
  TriangleMesh mesh;
  MeasurementSet set;
  std::unique_ptr<Measurer> measurer;
};

inline MeasuredToy measuredToy(int approxVertices = 1200, unsigned seed = 3) {
  MeasuredToy toy;
  toy.mesh = bodySizedTestMesh(approxVertices);
  std::mt19937 rng(seed);
  toy.mesh.vertices = toySubject(toy.mesh.vertices, toyCoefficients(rng));
  toy.set = toyMeasurements(toyLayout(approxVertices));
  toy.measurer = std::make_unique<Measurer>(toy.mesh.faces, toy.set);
  return toy;
}

// Seeded N(0, 2 mm) displacements of `rows` vertices.
inline Vertices randomDisplacement(Eigen::Index rows, unsigned seed) {
  return seededNoise(rows, std::normal_distribution<double>(0.0, 2.0), seed);
}

// Central difference of f along every coordinate of x (rows x 3), step h.
inline Vertices numericGradient(const std::function<double(const Vertices&)>& f, Vertices x,
                                double h) {
  Vertices g(x.rows(), 3);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c)
      g(i, c) = centralDifference(f, x, i, c, h);
  return g;
}

// max |a - b| / max |a|: the relative disagreement of two gradients.
inline double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(a.cwiseAbs().maxCoeff(), 1e-300);
}

} // namespace mensura::test
