#include "core/eval/MeasurementGaussian.h"

#include "core/population/makehuman/Random.h"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace mensura::eval {

MeasurementGaussian::MeasurementGaussian(const MeasurementStatistics& statistics)
    : MeasurementGaussian(statistics.mean, statistics.covariance) {}

MeasurementGaussian::MeasurementGaussian(Eigen::VectorXd mean, const Eigen::MatrixXd& covariance)
    : mean_(std::move(mean)) {
  const Eigen::Index m = mean_.size();
  if (m == 0 || covariance.rows() != m || covariance.cols() != m)
    throw std::invalid_argument("MeasurementGaussian: the covariance must be M x M for M means");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 *
                                                              (covariance + covariance.transpose()));
  const Eigen::VectorXd lambda = eigen.eigenvalues(); // ascending
  const double largest = lambda(m - 1);
  if (!(largest > 0.0))
    throw std::invalid_argument("MeasurementGaussian: the covariance has no variance");
  Eigen::Index first = 0;
  while (lambda(first) <= 1e-10 * largest)
    ++first;
  const Eigen::Index r = m - first;
  factor_.resize(m, r);
  whitener_.resize(r, m);
  for (Eigen::Index j = 0; j < r; ++j) {
    const Eigen::Index e = m - 1 - j; // largest first
    const double s = std::sqrt(lambda(e));
    factor_.col(j) = eigen.eigenvectors().col(e) * s;
    whitener_.row(j) = eigen.eigenvectors().col(e).transpose() / s;
  }
}

double MeasurementGaussian::mahalanobis(const Eigen::VectorXd& x) const {
  if (x.size() != mean_.size())
    throw std::invalid_argument("MeasurementGaussian::mahalanobis: wrong vector size");
  return (whitener_ * (x - mean_)).norm();
}

namespace {

Eigen::VectorXd standardNormal(makehuman::Random& random, Eigen::Index size) {
  Eigen::VectorXd u(size);
  for (Eigen::Index i = 0; i < size; ++i)
    u(i) = random.normal();
  return u;
}

template <typename Draw>
Eigen::MatrixXd sampleRows(const Eigen::VectorXd& mean, int count, const Draw& draw) {
  if (count < 0) throw std::invalid_argument("MeasurementGaussian: negative sample count");
  Eigen::MatrixXd rows(count, mean.size());
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x;
    int tries = 0;
    do {
      if (++tries > 1000)
        throw std::invalid_argument("MeasurementGaussian: the distribution reaches below zero "
                                    "too often to draw positive measurements");
      x = draw();
    } while ((x.array() <= 0.0).any());
    rows.row(i) = x.transpose();
  }
  return rows;
}

} // namespace

Eigen::MatrixXd MeasurementGaussian::sampleClose(int count, std::uint64_t seed) const {
  makehuman::Random random(seed);
  return sampleRows(mean_, count,
                    [&] { return Eigen::VectorXd(mean_ + factor_ * standardNormal(random, rank())); });
}

Eigen::MatrixXd MeasurementGaussian::sampleShell(double k, int count, std::uint64_t seed) const {
  if (!(k > 0.0)) throw std::invalid_argument("MeasurementGaussian: k must be positive");
  makehuman::Random random(seed);
  return sampleRows(mean_, count, [&] {
    Eigen::VectorXd u;
    do
      u = standardNormal(random, rank());
    while (u.norm() < 1e-12);
    return Eigen::VectorXd(mean_ + k * (factor_ * u.normalized())); // normalised normal: uniform
  });
}

} // namespace mensura::eval
