#include "core/population/synthetic/SegmentMap.h"

#include <algorithm>
#include <cassert>

namespace mensura::synth {

SegmentPose SegmentPose::identity(const SweptSection& core) {
  SegmentPose pose;
  pose.frame = core.frame;
  pose.axial = {{core.s0, core.s0}, {core.s1, core.s1}};
  pose.stations = {core.s0};
  pose.scales = {{1.0, 1.0, 1.0, 0.0, 0.0}};
  return pose;
}

void SegmentPose::setUniformScale(double section, double length) {
  for (auto& [t, s] : axial) s = t * length;
  for (auto& k : scales) k = {section, section, section, 0.0, 0.0};
}

SegmentMap::SegmentMap(const SweptSection& core, const SegmentPose& pose)
    : core_(&core), frame_(pose.frame), axial_(pose.axial) {
  assert(axial_.size() >= 2 && !pose.stations.empty());
  std::vector<Profiles<5>::Values> values(pose.scales.begin(), pose.scales.end());
  scales_ = Profiles<5>(pose.stations, values);
}

double SegmentMap::axial(double s) const {
  // Piecewise linear through the anchors, extended by the end pieces.
  std::size_t i = 0;
  while (i + 2 < axial_.size() && s > axial_[i + 1].first) ++i;
  const auto& [t0, u0] = axial_[i];
  const auto& [t1, u1] = axial_[i + 1];
  return u0 + (s - t0) * (u1 - u0) / (t1 - t0);
}

Vec3 SegmentMap::operator()(const Vec3& p) const {
  const Vec3 q = core_->frame.toLocal(p);
  const SweptSection::Slice c = core_->slice(std::clamp(q.y(), core_->s0, core_->s1));
  const Profiles<5>::Values k = scales_.evaluate(q.y());
  // Depth factor: front or back, blended smoothly across the sides so that the map has no
  // kink where the two meet.
  const double dz = q.z() - c.cz;
  const double band = 0.35 * std::min(c.frontDepth, c.backDepth);
  const double t = std::clamp(dz / band, -1.0, 1.0);
  const double front = 0.5 + 0.25 * t * (3.0 - t * t); // smoothstep from -1 to 1
  const double kz = k[2] + (k[1] - k[2]) * front;
  const Vec3 local(c.cx + k[3] + (q.x() - c.cx) * k[0], axial(q.y()), c.cz + k[4] + dz * kz);
  return frame_.toWorld(local);
}

} // namespace mensura::synth
