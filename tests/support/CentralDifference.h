#pragma once
// Central finite differences of a function of the vertex positions, the reference every
// analytic gradient in the tests is checked against.

#include "core/mesh/TriangleMesh.h"

#include <functional>

namespace mensura::test {

// (f(x + h e) - f(x - h e)) / 2h for e the unit vector of vertex v's coordinate c.
// f: in. x: in and out, restored before returning. v, c, h: in.
inline double centralDifference(const std::function<double(const Vertices&)>& f, Vertices& x,
                                Eigen::Index v, int c, double h) {
  const double keep = x(v, c);
  x(v, c) = keep + h;
  const double up = f(x);
  x(v, c) = keep - h;
  const double down = f(x);
  x(v, c) = keep;
  return (up - down) / (2 * h);
}

} // namespace mensura::test
