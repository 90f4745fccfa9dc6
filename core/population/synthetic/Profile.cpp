#include "core/population/synthetic/Profile.h"

#include <algorithm>
#include <cassert>

namespace mensura::synth {

template <std::size_t N>
Profiles<N>::Profiles(std::vector<double> xs, std::vector<Values> values)
    : xs_(std::move(xs)), ys_(std::move(values)) {
  assert(!xs_.empty() && xs_.size() == ys_.size());
  const std::size_t n = xs_.size();
  slopes_.assign(n, Values{});
  for (std::size_t i = 1; i + 1 < n; ++i) {
    assert(xs_[i] > xs_[i - 1] && xs_[i + 1] > xs_[i]);
    const double h0 = xs_[i] - xs_[i - 1], h1 = xs_[i + 1] - xs_[i];
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    for (std::size_t c = 0; c < N; ++c) {
      // Weighted harmonic mean of the neighbouring secants, zero at extrema: each piece stays
      // monotone. End slopes stay zero: flat ends.
      const double a = (ys_[i][c] - ys_[i - 1][c]) / h0, b = (ys_[i + 1][c] - ys_[i][c]) / h1;
      if (a * b > 0.0) slopes_[i][c] = (w0 + w1) / (w0 / a + w1 / b);
    }
  }
}

template <std::size_t N>
typename Profiles<N>::Values Profiles<N>::evaluate(double x, Values* derivatives) const {
  const std::size_t n = xs_.size();
  if (n == 1 || x <= xs_.front() || x >= xs_.back()) {
    if (derivatives) derivatives->fill(0.0);
    return x <= xs_.front() ? ys_.front() : ys_.back();
  }
  const std::size_t i =
      std::size_t(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin()) - 1;
  const double h = xs_[i + 1] - xs_[i];
  const double t = (x - xs_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * h;
  const double h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * h;
  Values out;
  for (std::size_t c = 0; c < N; ++c)
    out[c] = h00 * ys_[i][c] + h10 * slopes_[i][c] + h01 * ys_[i + 1][c] + h11 * slopes_[i + 1][c];
  if (derivatives) {
    const double d00 = (6 * t2 - 6 * t) / h, d10 = 3 * t2 - 4 * t + 1;
    const double d01 = -d00, d11 = 3 * t2 - 2 * t;
    for (std::size_t c = 0; c < N; ++c)
      (*derivatives)[c] = d00 * ys_[i][c] + d10 * slopes_[i][c] + d01 * ys_[i + 1][c] +
                          d11 * slopes_[i + 1][c];
  }
  return out;
}

template class Profiles<1>;
template class Profiles<5>;
template class Profiles<6>;

} // namespace mensura::synth
