#include "core/measure/ConvexHull2D.h"

#include <algorithm>

namespace mensura {

std::vector<int> convexHull2D(std::span<const Eigen::Vector2d> points) {
  std::vector<int> order; // finite points only: a NaN would break the sort's ordering
  order.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) order.push_back(static_cast<int>(i));
  const std::size_t n = order.size();
  if (n == 0) return {};
  const auto at = [&](int i) -> const Eigen::Vector2d& {
    return points[static_cast<std::size_t>(i)];
  };
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return at(i).x() != at(j).x() ? at(i).x() < at(j).x() : at(i).y() < at(j).y();
  });
  if (at(order.front()) == at(order.back())) return {order.front()};

  // > 0 when o -> a -> b turns counter-clockwise.
  const auto turn = [&](int o, int a, int b) {
    const Eigen::Vector2d u = at(a) - at(o), v = at(b) - at(o);
    return u.x() * v.y() - u.y() * v.x();
  };
  std::vector<int> hull(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) { // lower hull
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], order[i]) <= 0)
      --k;
    hull[k++] = order[i];
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = n - 1; i-- > 0;) { // upper hull
    while (k >= lower && turn(hull[k - 2], hull[k - 1], order[i]) <= 0)
      --k;
    hull[k++] = order[i];
  }
  hull.resize(k - 1); // the last point repeats the first
  return hull;
}

} // namespace mensura
