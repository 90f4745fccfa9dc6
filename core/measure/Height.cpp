#include "core/measure/Height.h"

namespace mensura {

int lowestVertex(const Vertices& vertices, const Eigen::Vector3d& up) {
  if (vertices.rows() == 0) return -1;
  Eigen::Index lowest = 0;
  (vertices * up).minCoeff(&lowest);
  return static_cast<int>(lowest);
}

Linearisation heightLinearisation(const Vertices& vertices, const Eigen::Vector3d& up, int top,
                                  int bottom) {
  Linearisation lin;
  if (bottom < 0) {
    bottom = lowestVertex(vertices, up);
    const Eigen::VectorXd level = vertices * up;
    for (Eigen::Index v = 0; v < level.size(); ++v)
      if (v != bottom && level(v) - level(bottom) < kFloorBand)
        lin.floorGuard.push_back(static_cast<int>(v));
  }
  lin.axis = up;
  lin.segments.push_back({{bottom, bottom, 0.0}, {top, top, 0.0}});
  lin.value = lin.segmentLength(lin.segments.front(), vertices);
  return lin;
}

} // namespace mensura
