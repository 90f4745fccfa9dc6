#include "core/fit/FoldRepair.h"

#include "core/fit/SmoothnessEnergy.h"
#include "core/mesh/MeshIntersections.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

namespace mensura {

namespace {

// Ring distance (0 at the corners of `faces`) of every vertex within `rings`, else -1.
std::vector<int> ringsAround(const std::vector<std::array<int, 2>>& pairs, const Faces& faces,
                             const MeshTopology& topology, int rings) {
  std::vector<int> ring(std::size_t(topology.vertexCount()), -1);
  std::vector<int> frontier;
  for (const auto& pair : pairs)
    for (const int f : pair)
      for (int k = 0; k < 3; ++k)
        if (int& r = ring[std::size_t(faces(f, k))]; r < 0) {
          r = 0;
          frontier.push_back(faces(f, k));
        }
  for (int d = 1; d <= rings && !frontier.empty(); ++d) {
    std::vector<int> next;
    for (const int v : frontier)
      for (const int u : topology.neighbours(v))
        if (int& r = ring[std::size_t(u)]; r < 0) {
          r = d;
          next.push_back(u);
        }
    frontier.swap(next);
  }
  return ring;
}

} // namespace

bool repairFolds(const Vertices& before, Vertices& after, const Faces& faces,
                 const MeshTopology& topology) {
  const auto pairs = intersectingTriangles(after, faces, {}, 1000);
  if (pairs.empty()) return true;
  const Eigen::SparseMatrix<double> l = SmoothnessEnergy(topology).laplacian();
  const Eigen::SparseMatrix<double> bilaplacian = l * l;
  const Vertices step = after - before;
  for (const int rings : {4, 8, 16}) {
    // Unknowns: the vertices within `rings`; the step holds everywhere else, and the
    // bi-Laplacian's reach of two rings ties the filled region smoothly to it.
    const std::vector<int> ring = ringsAround(pairs, faces, topology, rings);
    std::vector<int> unknown(ring.size(), -1);
    int count = 0;
    for (std::size_t v = 0; v < ring.size(); ++v)
      if (ring[v] >= 0) unknown[v] = count++;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 3);
    for (int col = 0; col < bilaplacian.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(bilaplacian, col); it; ++it) {
        const int row = unknown[std::size_t(it.row())];
        if (row < 0) continue;
        if (const int c = unknown[std::size_t(col)]; c >= 0)
          entries.emplace_back(row, c, it.value());
        else
          rhs.row(row) -= it.value() * step.row(col);
      }
    Eigen::SparseMatrix<double> a(count, count);
    a.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::MatrixXd filled = solver.solve(rhs);
    Vertices repaired = after;
    for (std::size_t v = 0; v < ring.size(); ++v)
      if (unknown[v] >= 0)
        repaired.row(Eigen::Index(v)) = before.row(Eigen::Index(v)) + filled.row(unknown[v]);
    if (intersectingTriangles(repaired, faces, {}, 1).empty()) {
      after = std::move(repaired);
      return true;
    }
  }
  return false;
}

} // namespace mensura
