#include "core/common/ChiSquared.h"

#include <cmath>
#include <stdexcept>

namespace mensura {

namespace {
// P(a, x) by its power series; converges quickly for x < a + 1.
double gammaSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) = 1 - P(a, x) by its continued fraction (modified Lentz); for x >= a + 1.
double gammaContinuedFraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}
} // namespace

double chiSquaredCdf(double x, int k) {
  if (k < 1) throw std::invalid_argument("chi-squared: degrees of freedom must be at least 1");
  if (!(x > 0.0)) return 0.0;
  if (std::isinf(x)) return 1.0;
  const double a = 0.5 * k, half = 0.5 * x;
  return half < a + 1.0 ? gammaSeries(a, half) : 1.0 - gammaContinuedFraction(a, half);
}

double chiSquaredQuantile(double p, int k) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("chi-squared quantile: p must be in (0, 1)");
  double lo = 0.0, hi = k + 10.0 * std::sqrt(2.0 * k) + 50.0;
  while (chiSquaredCdf(hi, k) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquaredCdf(mid, k) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace mensura
