#pragma once
// Feature analysis (paper §3.2, after Allen et al.): a linear map with intercept from a full
// measurement vector P (mm) to the PCA weights normalised by their standard deviations,
// z = W / sd = coefficients * [P; 1].
//
// Fitted by ridge (Tikhonov) regression on standardised measurements, so the fit is defined
// when measurements are collinear (left and right lengths of a symmetric population), when
// there are fewer subjects than measurements, or when a measurement is constant. Each PCA
// component c gets its own ridge weight alpha_c, chosen by generalised cross-validation
// (Golub, Heath & Wahba 1979): the alpha minimising
//   GCV_c(alpha) = n |z_c - H z_c|^2 / (n - 1 - tr H)^2
// (H the hat matrix of the standardised, centred measurements; the intercept costs one degree
// of freedom) over alpha = 0 and a log grid from 1e-12 to 1e2 times the largest squared
// singular value, over the directions whose singular value is at least kNegligibleSpread of
// the largest (core/model/NegligibleSpread.h). A component the measurements predict well gets (nearly) zero, i.e. ordinary
// least squares as in the paper; one they do not predict (fine detail, noise) is shrunk
// towards the mean instead of fitting noise. One shared alpha would let the many unpredictable
// components drag the well-predicted ones towards the mean as well.

#include "core/model/Model.h"

#include <Eigen/Core>

namespace mensura {

// measurements: in, n x M, row i the measurements of training subject i (finite)
// weights:      in, n x k, row i the normalised PCA weights of subject i
// Throws std::invalid_argument for fewer than 2 subjects, mismatched rows or non-finite input.
FeatureAnalysis fitFeatureAnalysis(const Eigen::MatrixXd& measurements,
                                   const Eigen::MatrixXd& weights);

// coefficients * [P; 1]: the normalised weights for the full measurement vector P (size M).
Eigen::VectorXd normalisedWeights(const FeatureAnalysis& fa, const Eigen::VectorXd& measurements);

// Each entry clamped to [-l, l] (paper §3.3): l standard deviations along every component.
Eigen::VectorXd clampWeights(const Eigen::VectorXd& normalised, double l);

} // namespace mensura
