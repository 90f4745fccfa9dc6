#include "core/fit/SmoothnessSolver.h"

#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace mensura {

SmoothnessSolver::SmoothnessSolver(const SmoothnessEnergy& smoothness) {
  const int n = smoothness.vertexCount();
  Eigen::SparseMatrix<double> f = 4.0 * smoothness.laplacian();
  for (int i = 0; i < n; ++i)
    f.coeffRef(i, i) += shift;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(f);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("the smoothness system could not be factorised");

  permutation_ = ldlt.permutationP().indices();
  inverseDiagonal_ = ldlt.vectorD().cwiseInverse();
  const Eigen::SparseMatrix<double>& l = ldlt.matrixL().nestedExpression();
  columnStart_.assign(std::size_t(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    columnStart_[std::size_t(j)] = static_cast<int>(rowIndex_.size());
    for (Eigen::SparseMatrix<double>::InnerIterator it(l, j); it; ++it)
      if (it.row() > j) {
        rowIndex_.push_back(static_cast<int>(it.row()));
        value_.push_back(float(it.value()));
      }
  }
  columnStart_[std::size_t(n)] = static_cast<int>(rowIndex_.size());
}

void SmoothnessSolver::solve(const Vertices& b, Vertices& x) const {
  const int n = vertexCount();
  if (b.rows() != n) throw std::invalid_argument("SmoothnessSolver: wrong vertex count");
  thread_local Vertices permuted; // per thread, so solve() stays const and thread-safe
  permuted.resize(n, 3);
  for (int i = 0; i < n; ++i)
    permuted.row(permutation_(i)) = b.row(i);
  double* y = permuted.data(); // row-major: vertex j is y[3j .. 3j + 2]
  const int* start = columnStart_.data();
  const int* row = rowIndex_.data();
  const float* l = value_.data();
  for (int j = 0; j < n; ++j) { // L y = P b
    const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int p = start[j]; p < start[j + 1]; ++p) {
      double* yi = y + 3 * row[p];
      yi[0] -= l[p] * y0;
      yi[1] -= l[p] * y1;
      yi[2] -= l[p] * y2;
    }
  }
  for (int j = 0; j < n; ++j)
    permuted.row(j) *= inverseDiagonal_(j);
  for (int j = n - 1; j >= 0; --j) { // L^T z = D^-1 y
    double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int p = start[j]; p < start[j + 1]; ++p) {
      const double* yi = y + 3 * row[p];
      y0 -= l[p] * yi[0];
      y1 -= l[p] * yi[1];
      y2 -= l[p] * yi[2];
    }
    y[3 * j] = y0;
    y[3 * j + 1] = y1;
    y[3 * j + 2] = y2;
  }
  x.resize(n, 3);
  for (int i = 0; i < n; ++i)
    x.row(i) = permuted.row(permutation_(i));
}

} // namespace mensura
