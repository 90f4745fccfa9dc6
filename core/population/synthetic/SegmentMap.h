#pragma once
// How one segment moves from the template to a subject, expressed in the coordinates of the
// segment's core section (axial s, lateral x, front z): the core frame moves and turns, s is
// remapped piecewise linearly through anchors (segment lengths, station heights), and the
// cross-section is scaled about its centre line by factors given at stations along s (width,
// front depth, back depth) and shifted. A point on the template's core surface lands on the
// subject's core surface; points around it (blends, features) follow smoothly.

#include "core/population/synthetic/Profile.h"
#include "core/population/synthetic/SdfPrimitives.h"

#include <array>
#include <utility>
#include <vector>

namespace mensura::synth {

struct SegmentPose {
  Frame frame; // the subject's core frame
  // (template s, subject s), both increasing; beyond the ends the end pieces extend.
  std::vector<std::pair<double, double>> axial;
  // Template s of the stations, increasing, and per station: width, front and back depth
  // factors, then the shift of the centre line in x and z (mm).
  std::vector<double> stations;
  std::vector<std::array<double, 5>> scales;

  // The template's own pose: nothing moves.
  static SegmentPose identity(const SweptSection& core);
  // Uniform scaling of the section and the length by `length` about s = 0.
  void setUniformScale(double section, double length);
};

class SegmentMap {
public:
  // core: in, the template's core section (kept by reference); pose: in
  SegmentMap(const SweptSection& core, const SegmentPose& pose);

  // Where template point p goes.
  Vec3 operator()(const Vec3& p) const;
  // Subject s for template s.
  double axial(double s) const;

private:
  const SweptSection* core_;
  Frame frame_;
  std::vector<std::pair<double, double>> axial_;
  Profiles<5> scales_;
};

} // namespace mensura::synth
