#pragma once
// The training measurements as a Gaussian, and the measurements a designer did not set,
// inferred from the ones they did: the mean of the training Gaussian conditioned on the given
// values, mu_u + S_ug S_gg^+ (P_g - mu_g). S_gg^+ is a pseudo-inverse of the correlation
// matrix without its negligible directions (core/model/NegligibleSpread.h), so measurements
// that are copies of each other (left and right lengths of a symmetric population) neither make
// it singular nor turn a real person's tenth of a millimetre between them into metres.

#include "core/model/Model.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace mensura {

// measurements: in, n x M (n >= 2). Mean, sample covariance (n - 1), per-column min and max.
MeasurementStatistics measurementStatistics(const Eigen::MatrixXd& measurements);

struct InferredMeasurements {
  Eigen::VectorXd values;     // M: the given value, or the conditional mean
  std::vector<bool> inferred; // M: true where the value was not given
  // M: where inferred, the conditional standard deviation, sqrt(S_uu - S_ug S_gg^+ S_gu) on
  // the diagonal: how far a body with the given values typically lies from the value; 0 where
  // given.
  Eigen::VectorXd sd;
};

// statistics: in, of M measurements; given: in, M entries, nullopt = not set.
// With nothing given every value is the training mean. Throws std::invalid_argument for a
// wrong size.
InferredMeasurements inferMeasurements(const MeasurementStatistics& statistics,
                                       const std::vector<std::optional<double>>& given);

} // namespace mensura
