#include "core/population/synthetic/BodyDeformer.h"

#include <vector>

namespace mensura::synth {

BodyDeformer::BodyDeformer(const BodyTemplate& t) : t_(t) {}

SubjectPose BodyDeformer::templatePose() const {
  SubjectPose pose;
  for (int s = 0; s < segmentCount; ++s)
    pose.segments[std::size_t(s)] = SegmentPose::identity(t_.shape.segment(Segment(s)).core);
  return pose;
}

Vertices BodyDeformer::deform(const SubjectPose& pose) const {
  std::vector<SegmentMap> maps;
  maps.reserve(segmentCount);
  for (int s = 0; s < segmentCount; ++s)
    maps.emplace_back(t_.shape.segment(Segment(s)).core, pose.segments[std::size_t(s)]);
  const int n = t_.mesh.vertexCount();
  Vertices out(n, 3);
  for (int v = 0; v < n; ++v) {
    Vec3 p = t_.mesh.vertices.row(v).transpose();
    for (int m = 0; m < morphCount; ++m)
      if (pose.morphs[std::size_t(m)] != 0.0)
        p += pose.morphs[std::size_t(m)] * t_.morphs[std::size_t(m)].row(v).transpose();
    const VertexWeights& w = t_.weights[std::size_t(v)];
    Vec3 q = Vec3::Zero();
    for (int k = 0; k < 4 && w.segment[std::size_t(k)] >= 0; ++k)
      q += double(w.weight[std::size_t(k)]) * maps[std::size_t(w.segment[std::size_t(k)])](p);
    out.row(v) = q.transpose();
  }
  return out;
}

} // namespace mensura::synth
