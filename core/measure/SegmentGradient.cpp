#include "core/measure/SegmentGradient.h"

#include <algorithm>

namespace mensura {

void addSurfacePointGradient(const SurfacePoint& p, const Eigen::Vector3d& g, VertexGradient& out) {
  if (p.a == p.b || p.t == 0.0) {
    out.emplace_back(p.a, g);
    return;
  }
  if (p.t != 1.0) out.emplace_back(p.a, (1.0 - p.t) * g);
  out.emplace_back(p.b, p.t * g);
}

void compactGradient(VertexGradient& gradient) {
  std::sort(gradient.begin(), gradient.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < gradient.size(); ++i) {
    if (kept > 0 && gradient[kept - 1].first == gradient[i].first)
      gradient[kept - 1].second += gradient[i].second;
    else
      gradient[kept++] = gradient[i];
  }
  gradient.resize(kept);
}

VertexGradient segmentLengthGradient(const Linearisation& lin, const Vertices& vertices) {
  VertexGradient out;
  out.reserve(lin.segments.size() * 4);
  for (const Segment& s : lin.segments) {
    const Eigen::Vector3d d = s.to.position(vertices) - s.from.position(vertices);
    Eigen::Vector3d g; // d length / d (to - from)
    if (lin.axis) {
      const double along = lin.axis->dot(d);
      if (along == 0.0) continue;
      g = along > 0 ? *lin.axis : Eigen::Vector3d(-*lin.axis);
    } else {
      const double length = d.norm();
      if (length == 0.0) continue;
      g = d / length;
    }
    addSurfacePointGradient(s.to, g, out);
    addSurfacePointGradient(s.from, -g, out);
  }
  compactGradient(out);
  return out;
}

} // namespace mensura
