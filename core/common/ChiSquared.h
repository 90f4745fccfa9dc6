#pragma once
// The chi-squared distribution with k degrees of freedom: the distribution of the squared
// Mahalanobis distance of a draw from a k-dimensional Gaussian. It says how unusual a body is
// in a shape space (a Mahalanobis distance of 13 is typical with 199 components, far out with
// 2) and how large the ellipsoid is that holds a given share of a Gaussian population.

namespace mensura {

// P(X <= x) for X ~ chi-squared(k); 0 for x <= 0. k >= 1. The regularised lower incomplete
// gamma function P(k/2, x/2), by its series below a + 1 and its continued fraction above.
double chiSquaredCdf(double x, int k);

// The x with chiSquaredCdf(x, k) = p, for p in (0, 1) (bisection to ~1e-12 relative).
double chiSquaredQuantile(double p, int k);

} // namespace mensura
