#pragma once
// Boundary manikins (the "family of cases" of ergonomics practice, as in RAMSIS and Siemens
// Jack): the bodies on the surface of the ellipsoid that holds a chosen share (the coverage)
// of a population's Gaussian distribution of k key measurements, for instance stature, chest,
// waist and hip. A product that fits them fits that share of the population, as far as those
// measurements go.
//
// With mean mu and covariance S = V L V^T (eigenvectors V, eigenvalues L), a point x lies on
// the coverage ellipsoid when its squared Mahalanobis distance (x - mu)^T S^-1 (x - mu) equals
// r^2 = the chi-squared(k) quantile of the coverage. The family is either
//   - the 2k axis ends: mu +- r sqrt(l_i) v_i, the extremes along each principal axis; or
//   - the 2^k corners: mu + (r / sqrt k) V L^1/2 s for every sign vector s in {-1, +1}^k,
//     the points of the ellipsoid diagonally between the axes.
// With k = 1 the two axis ends are the (1 - c)/2 and (1 + c)/2 quantiles, e.g. P2.5 and P97.5
// for 95 %.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mensura {

enum class ManikinLayout { AxisEnds, Corners };

struct ManikinFamily {
  double radius = 0;               // r: the Mahalanobis distance of every body
  std::vector<std::string> names;  // per body: "axis 1 +", ... or "corner + - + +"
  Eigen::MatrixXd values;          // bodies x k, in the units of the mean
};

// mean: in, k >= 1; covariance: in, k x k symmetric positive definite; coverage: in, (0, 1).
// Corners: k <= 10 (1024 bodies). Throws std::invalid_argument otherwise.
ManikinFamily boundaryManikins(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance,
                               double coverage, ManikinLayout layout);

} // namespace mensura
