#include "core/eval/SharedGplvm.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <LBFGS.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace mensura::eval {
namespace {

constexpr double logTwoPi = 1.8378770664093453;

using Objective = std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>;

// L-BFGS from x (in: start, out: best point seen). A line search that cannot make progress
// ends the run at the best point; returns the number of objective evaluations.
int minimise(const Objective& f, Eigen::VectorXd& x, int maxIterations) {
  if (maxIterations <= 0) return 0;
  LBFGSpp::LBFGSParam<double> param;
  param.m = 10;
  param.epsilon = 1e-6;
  param.epsilon_rel = 1e-8;
  param.past = 5;
  param.delta = 1e-10;
  param.max_iterations = maxIterations;
  param.max_linesearch = 40;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);
  Eigen::VectorXd best = x;
  double bestValue = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  const auto tracked = [&](const Eigen::VectorXd& at, Eigen::VectorXd& gradient) {
    ++evaluations;
    const double value = f(at, gradient);
    if (!std::isfinite(value) || !gradient.allFinite()) {
      gradient.setZero();
      return std::numeric_limits<double>::infinity();
    }
    if (value < bestValue) {
      bestValue = value;
      best = at;
    }
    return value;
  };
  double fx = 0.0;
  try {
    solver.minimize(tracked, x, fx);
  } catch (const std::runtime_error&) { // the line search failed: keep the best point
  } catch (const std::logic_error&) { // not a descent direction (rounding near the optimum)
  }
  x = best;
  return evaluations;
}

Eigen::MatrixXd initialLatents(const std::vector<Eigen::MatrixXd>& views, int q) {
  // Each view weighs the same in the concatenation: its total variance is made 1.
  const Eigen::Index n = views.front().rows();
  Eigen::Index columns = 0;
  for (const Eigen::MatrixXd& y : views)
    columns += y.cols();
  Eigen::MatrixXd joint(n, columns);
  Eigen::Index at = 0;
  for (const Eigen::MatrixXd& y : views) {
    const double total = y.squaredNorm() / double(n);
    joint.middleCols(at, y.cols()) = total > 0.0 ? Eigen::MatrixXd(y / std::sqrt(total)) : y;
    at += y.cols();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(joint * joint.transpose());
  Eigen::MatrixXd x(n, q);
  for (int j = 0; j < q; ++j) {
    const Eigen::Index e = n - 1 - j;
    Eigen::VectorXd column = eigen.eigenvectors().col(e) * std::sqrt(std::max(eigen.eigenvalues()(e), 0.0));
    // A sign that does not depend on the eigensolver: largest-magnitude entry positive.
    Eigen::Index largest = 0;
    column.cwiseAbs().maxCoeff(&largest);
    if (column(largest) < 0.0) column = -column;
    x.col(j) = column;
  }
  // Unit variance along the first latent direction; the others keep their relative sizes.
  const double sd = std::sqrt(x.col(0).squaredNorm() / double(n));
  return sd > 0.0 ? Eigen::MatrixXd(x / sd) : x;
}

} // namespace

SharedGplvm::SharedGplvm(const std::vector<GplvmView>& views, const SharedGplvmOptions& options)
    : options_(options) {
  if (views.empty()) throw std::invalid_argument("SharedGplvm: no view");
  const Eigen::Index n = views.front().data.rows();
  if (n < 3) throw std::invalid_argument("SharedGplvm: at least three training points needed");
  if (options.latentDimensions < 1 || options.latentDimensions >= n)
    throw std::invalid_argument("SharedGplvm: the latent dimension must be in [1, n)");
  for (const GplvmView& v : views) {
    if (v.data.rows() != n || v.data.cols() < 1)
      throw std::invalid_argument("SharedGplvm: every view needs the same rows and a column");
    if (!v.data.allFinite()) throw std::invalid_argument("SharedGplvm: non-finite view data");
  }

  std::vector<Eigen::MatrixXd> scaledViews;
  for (const GplvmView& v : views) {
    View view;
    view.offset = v.data.colwise().mean().transpose();
    const Eigen::MatrixXd centred = v.data.rowwise() - view.offset.transpose();
    const Eigen::VectorXd variance = centred.colwise().squaredNorm().transpose() / double(n - 1);
    if (v.scaling == GplvmView::Scaling::PerColumn) {
      view.scale = variance.cwiseSqrt();
    } else {
      view.scale = Eigen::VectorXd::Constant(variance.size(), std::sqrt(variance.mean()));
    }
    for (Eigen::Index j = 0; j < view.scale.size(); ++j)
      if (!(view.scale(j) > 0.0)) view.scale(j) = 1.0; // a constant column stays 0 after centring
    view.y = centred.array().rowwise() / view.scale.transpose().array();
    // A data-driven start: the RBF carries most of the (unit) variance, little noise.
    view.kernel.logVariance = 0.0;
    view.kernel.logInverseWidth = 0.0;
    view.kernel.logBias = std::log(0.01);
    view.kernel.logNoise = std::log(0.05);
    scaledViews.push_back(view.y);
    views_.push_back(std::move(view));
  }
  latents_ = initialLatents(scaledViews, options.latentDimensions);

  Eigen::VectorXd packed = packedParameters();
  const Objective f = [this](const Eigen::VectorXd& p, Eigen::VectorXd& g) {
    return negativeLogLikelihood(p, &g);
  };
  minimise(f, packed, options.trainingIterations);
  const Eigen::Index q = options.latentDimensions;
  latents_ = Eigen::Map<const Eigen::MatrixXd>(packed.data(), n, q);
  for (std::size_t v = 0; v < views_.size(); ++v)
    views_[v].kernel = RbfBiasWhiteKernel::fromVector(
        packed.segment<4>(n * q + 4 * Eigen::Index(v)));
  trainedNll_ = negativeLogLikelihood(packed, nullptr);
  for (View& view : views_)
    prepare(view);
}

void SharedGplvm::prepare(View& view) const {
  const Eigen::LLT<Eigen::MatrixXd> llt(view.kernel.covariance(latents_));
  const Eigen::Index n = latents_.rows();
  view.inverse = llt.solve(Eigen::MatrixXd::Identity(n, n));
  view.weights = llt.solve(view.y);
}

Eigen::VectorXd SharedGplvm::packedParameters() const {
  const Eigen::Index n = latents_.rows(), q = latents_.cols();
  Eigen::VectorXd p(n * q + 4 * Eigen::Index(views_.size()));
  p.head(n * q) = Eigen::Map<const Eigen::VectorXd>(latents_.data(), n * q);
  for (std::size_t v = 0; v < views_.size(); ++v)
    p.segment<4>(n * q + 4 * Eigen::Index(v)) = views_[v].kernel.vector();
  return p;
}

double SharedGplvm::negativeLogLikelihood(const Eigen::VectorXd& packed,
                                          Eigen::VectorXd* gradient) const {
  const Eigen::Index n = latents_.rows(), q = latents_.cols();
  if (packed.size() != n * q + 4 * Eigen::Index(views_.size()))
    throw std::invalid_argument("SharedGplvm: wrong parameter vector size");
  const Eigen::Map<const Eigen::MatrixXd> x(packed.data(), n, q);
  double total = 0.5 * x.squaredNorm();
  Eigen::MatrixXd gx = x;
  if (gradient) gradient->resize(packed.size());
  const Eigen::MatrixXd d2 = squaredDistances(x);
  for (std::size_t v = 0; v < views_.size(); ++v) {
    const Eigen::Index at = n * q + 4 * Eigen::Index(v);
    const RbfBiasWhiteKernel kernel = RbfBiasWhiteKernel::fromVector(packed.segment<4>(at));
    const Eigen::MatrixXd& y = views_[v].y;
    const double d = double(y.cols());
    const Eigen::MatrixXd r = kernel.variance() * (-0.5 * kernel.inverseWidth() * d2).array().exp();
    Eigen::MatrixXd k = r.array() + kernel.bias();
    k.diagonal().array() += kernel.noise();
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
    const double logDet = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
    const Eigen::MatrixXd ay = llt.solve(y); // K^-1 Y
    total += 0.5 * d * logDet + 0.5 * (y.array() * ay.array()).sum() + 0.5 * double(n) * d * logTwoPi;
    if (!gradient) continue;
    // G = dL/dK = (D K^-1 - K^-1 Y Y^T K^-1) / 2
    const Eigen::MatrixXd g =
        0.5 * (d * llt.solve(Eigen::MatrixXd::Identity(n, n)) - ay * ay.transpose());
    const Eigen::MatrixXd gr = g.cwiseProduct(r);
    (*gradient)(at + 0) = gr.sum();
    (*gradient)(at + 1) = (gr.array() * d2.array()).sum() * (-0.5 * kernel.inverseWidth());
    (*gradient)(at + 2) = g.sum() * kernel.bias();
    (*gradient)(at + 3) = g.trace() * (kernel.noise() - RbfBiasWhiteKernel::noiseFloor);
    // dL/dx_i = 2 sum_j G_ij dK_ij/dx_i, dK_ij/dx_i = -gamma (x_i - x_j) r_ij
    const Eigen::VectorXd rowSums = gr.rowwise().sum();
    gx -= 2.0 * kernel.inverseWidth() * (rowSums.asDiagonal() * x - gr * x);
  }
  if (gradient) gradient->head(n * q) = Eigen::Map<const Eigen::VectorXd>(gx.data(), n * q);
  return total;
}

Eigen::VectorXd SharedGplvm::scaled(int view, const Eigen::VectorXd& values) const {
  const View& v = views_.at(std::size_t(view));
  if (values.size() != v.offset.size())
    throw std::invalid_argument("SharedGplvm: wrong number of values for the view");
  return (values - v.offset).cwiseQuotient(v.scale);
}

double SharedGplvm::latentObjective(int view, const Eigen::VectorXd& scaledValues,
                                    const std::vector<int>& givenColumns,
                                    const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  const View& v = views_.at(std::size_t(view));
  const RbfBiasWhiteKernel& kernel = v.kernel;
  const Eigen::Index n = latents_.rows();
  const Eigen::MatrixXd diff = (-latents_).rowwise() + x.transpose(); // row j: x - x_j
  const Eigen::VectorXd rbf =
      kernel.variance() *
      (-0.5 * kernel.inverseWidth() * diff.rowwise().squaredNorm()).array().exp();
  const Eigen::VectorXd k = rbf.array() + kernel.bias();
  const Eigen::VectorXd ak = v.inverse * k;
  const double s2 = std::max(kernel.selfCovariance() - k.dot(ak), RbfBiasWhiteKernel::noiseFloor);
  const double g = double(givenColumns.size());
  Eigen::VectorXd residual(Eigen::Index(givenColumns.size()));
  for (std::size_t c = 0; c < givenColumns.size(); ++c)
    residual(Eigen::Index(c)) =
        scaledValues(givenColumns[c]) - v.weights.col(givenColumns[c]).dot(k);
  const double rr = residual.squaredNorm();
  const double value = 0.5 * g * std::log(s2) + 0.5 * rr / s2 + 0.5 * x.squaredNorm();
  if (gradient) {
    const Eigen::MatrixXd dk = -kernel.inverseWidth() * (rbf.asDiagonal() * diff); // n x q
    const Eigen::VectorXd ds2 = -2.0 * dk.transpose() * ak;                       // q
    Eigen::VectorXd weighted = Eigen::VectorXd::Zero(n); // sum_c r_c * weights(:, c)
    for (std::size_t c = 0; c < givenColumns.size(); ++c)
      weighted += residual(Eigen::Index(c)) * v.weights.col(givenColumns[c]);
    const Eigen::VectorXd rdmu = dk.transpose() * weighted; // r^T dmu/dx
    *gradient = (0.5 * g / s2 - 0.5 * rr / (s2 * s2)) * ds2 - rdmu / s2 + x;
  }
  return value;
}

Eigen::VectorXd SharedGplvm::latentFor(int view, const Eigen::VectorXd& values,
                                       const std::vector<bool>& given) const {
  const View& v = views_.at(std::size_t(view));
  if (given.size() != std::size_t(v.offset.size()))
    throw std::invalid_argument("SharedGplvm: one flag per column of the view expected");
  std::vector<int> columns;
  for (std::size_t c = 0; c < given.size(); ++c)
    if (given[c]) columns.push_back(int(c));
  if (columns.empty()) throw std::invalid_argument("SharedGplvm: nothing observed");
  Eigen::VectorXd filled = values;
  for (std::size_t c = 0; c < given.size(); ++c)
    if (!given[c]) filled(Eigen::Index(c)) = v.offset(Eigen::Index(c));
  const Eigen::VectorXd y = scaled(view, filled);
  if (!y.allFinite()) throw std::invalid_argument("SharedGplvm: non-finite observation");

  // Starting points: the training latents whose observations are nearest on the given columns.
  const Eigen::Index n = latents_.rows();
  std::vector<std::pair<double, Eigen::Index>> nearest;
  for (Eigen::Index i = 0; i < n; ++i) {
    double d = 0.0;
    for (const int c : columns)
      d += (v.y(i, c) - y(c)) * (v.y(i, c) - y(c));
    nearest.emplace_back(d, i);
  }
  const std::size_t starts =
      std::min<std::size_t>(std::size_t(std::max(options_.predictionStarts, 1)), nearest.size());
  std::partial_sort(nearest.begin(), nearest.begin() + std::ptrdiff_t(starts), nearest.end());

  const Objective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    return latentObjective(view, y, columns, x, &g);
  };
  Eigen::VectorXd best;
  double bestValue = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < starts; ++s) {
    Eigen::VectorXd x = latents_.row(nearest[s].second).transpose();
    minimise(f, x, options_.predictionIterations);
    const double value = latentObjective(view, y, columns, x, nullptr);
    if (value < bestValue) {
      bestValue = value;
      best = x;
    }
  }
  return best;
}

Eigen::VectorXd SharedGplvm::meanAt(int view, const Eigen::VectorXd& x) const {
  const View& v = views_.at(std::size_t(view));
  if (x.size() != latents_.cols()) throw std::invalid_argument("SharedGplvm: wrong latent size");
  const Eigen::VectorXd k = v.kernel.cross(x, latents_);
  return (v.weights.transpose() * k).cwiseProduct(v.scale) + v.offset;
}

Eigen::VectorXd SharedGplvm::predict(int from, const Eigen::VectorXd& values,
                                     const std::vector<bool>& given, int to) const {
  return meanAt(to, latentFor(from, values, given));
}

} // namespace mensura::eval
