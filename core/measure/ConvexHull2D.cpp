#include "core/measure/ConvexHull2D.h"

#include <algorithm>
#include <numeric>

namespace mensura {

std::vector<int> convexHull2D(std::span<const Eigen::Vector2d> points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto at = [&](int i) -> const Eigen::Vector2d& {
    return points[static_cast<std::size_t>(i)];
  };
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return at(i).x() != at(j).x() ? at(i).x() < at(j).x() : at(i).y() < at(j).y();
  });
  if (n == 0) return {};
  if (at(order.front()) == at(order.back())) return {order.front()};

  // > 0 when o -> a -> b turns counter-clockwise.
  const auto turn = [&](int o, int a, int b) {
    const Eigen::Vector2d u = at(a) - at(o), v = at(b) - at(o);
    return u.x() * v.y() - u.y() * v.x();
  };
  std::vector<int> hull(static_cast<std::size_t>(2 * n));
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) { // lower hull
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], order[static_cast<std::size_t>(i)]) <= 0)
      --k;
    hull[k++] = order[static_cast<std::size_t>(i)];
  }
  const std::size_t lower = k + 1;
  for (int i = n - 2; i >= 0; --i) { // upper hull
    while (k >= lower && turn(hull[k - 2], hull[k - 1], order[static_cast<std::size_t>(i)]) <= 0)
      --k;
    hull[k++] = order[static_cast<std::size_t>(i)];
  }
  hull.resize(k - 1); // the last point repeats the first
  return hull;
}

} // namespace mensura
