#pragma once
// Makes a subject's vertices from the template: add the morphs (in template space), then move
// every vertex by the weighted blend of its segments' maps. Same vertex count and order as the
// template by construction. Made once per template; deform() is const and thread-safe.

#include "core/population/synthetic/BodyTemplate.h"
#include "core/population/synthetic/SegmentMap.h"

#include <array>

namespace mensura::synth {

struct SubjectPose {
  std::array<SegmentPose, segmentCount> segments;
  std::array<double, morphCount> morphs{}; // amplitudes, 0 = none, 1 = the typical amount
};

class BodyDeformer {
public:
  explicit BodyDeformer(const BodyTemplate& t); // keeps a reference to t

  // The pose that reproduces the template.
  SubjectPose templatePose() const;
  // pose: in; returns one row per template vertex.
  Vertices deform(const SubjectPose& pose) const;

private:
  const BodyTemplate& t_;
};

} // namespace mensura::synth
