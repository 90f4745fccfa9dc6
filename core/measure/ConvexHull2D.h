#pragma once
// Convex hull of points in a plane (Andrew's monotone chain, O(n log n)).

#include <Eigen/Core>

#include <span>
#include <vector>

namespace mensura {

// Indices into `points` of the hull's corners, counter-clockwise, starting at the point with the
// smallest (x, y). Repeated and collinear points are left out; all points equal give one index,
// all on a line the two extremes. Non-finite points are ignored; none left gives an empty hull.
std::vector<int> convexHull2D(std::span<const Eigen::Vector2d> points);

} // namespace mensura
