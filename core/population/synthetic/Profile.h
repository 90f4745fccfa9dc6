#pragma once
// Smooth profiles through knots: monotone piecewise cubic (Fritsch-Butland slopes), so that a
// profile never overshoots between knots, and constant beyond the end knots. `Profiles` holds
// several channels on the same knots and evaluates them together (one search, one set of
// basis functions): the swept sections of the body evaluate six at every SDF query.

#include <array>
#include <cstddef>
#include <vector>

namespace mensura::synth {

template <std::size_t N>
class Profiles {
public:
  using Values = std::array<double, N>;

  Profiles() = default;
  // xs: in, strictly increasing, at least one; values: in, one row per knot.
  Profiles(std::vector<double> xs, std::vector<Values> values);

  // The channels at x; derivatives: out, optional, d value / dx per channel.
  Values evaluate(double x, Values* derivatives = nullptr) const;

  const std::vector<double>& knots() const { return xs_; }
  const std::vector<Values>& values() const { return ys_; }
  bool empty() const { return xs_.empty(); }

private:
  std::vector<double> xs_;
  std::vector<Values> ys_, slopes_;
};

using Profile1 = Profiles<1>;

} // namespace mensura::synth
