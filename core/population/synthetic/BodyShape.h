#pragma once
// The template body as a signed-distance field: SDF primitives grouped by segment, each
// segment's primitives blended together, segments blended along the limb chains and onto the
// torso. Also carries, per segment, the "core" swept section that the deformation to each
// subject is expressed in (see SegmentMap.h).

#include "core/population/synthetic/BodySegments.h"
#include "core/population/synthetic/SdfPrimitives.h"

#include <array>
#include <variant>
#include <vector>

namespace mensura::synth {

struct Primitive {
  enum class Op { Union, Subtract, Intersect };
  std::variant<Ellipsoid, RoundCone, SweptSection> shape;
  Op op = Op::Union;
  double blend = 0.0; // blend radius with what the segment already has (mm)

  double distance(const Vec3& p) const {
    return std::visit([&](const auto& s) { return s.distance(p); }, shape);
  }
  Box bounds() const {
    return std::visit([](const auto& s) { return s.bounds(); }, shape);
  }
};

// The template's joints and reference points (left side; the right side mirrors x).
struct TemplateSkeleton {
  Vec3 shoulder, elbow, wrist; // joint centres
  Vec3 hip, knee, ankle;
  Vec3 neckBase, neckTop, headCentre;
  Vec3 handAxis;               // unit, down the hand
  Vec3 footForward;            // unit, along the foot
};

// Optional extra volume on the template, for the displacement fields ("morphs") that subjects
// mix in: 1 is a typical amount, 0 leaves the template as it is.
struct ShapeFeatures {
  double bust = 0.0;     // breasts
  double belly = 0.0;    // a protruding lower abdomen
  double buttocks = 0.0; // fuller, more protruding buttocks
  double muscle = 0.0;   // larger deltoids, pectorals and calves
};

struct SegmentShape {
  std::vector<Primitive> primitives; // the first is the core section's own primitive
  std::vector<Box> bounds;           // per primitive, padded by its blend
  Box box;                           // all of them
  SweptSection core;                 // the section the segment map is expressed in
  double join = 0.0;                 // blend radius onto the previous segment of its chain
};

class BodyShape {
public:
  // The template: an adult of mean proportions (between the ANSUR II male and female means),
  // standing in the survey posture; `features` adds volume for the morphs.
  static BodyShape makeTemplate(const ShapeFeatures& features = {});
  static const TemplateSkeleton& skeleton();

  // Signed distance of the whole body (mm, negative inside).
  double distance(const Vec3& p) const;
  // The central-difference gradient of distance().
  Vec3 gradient(const Vec3& p, double h = 0.25) const;
  // Distance to one segment on its own (its primitives, blended among themselves).
  double segmentDistance(Segment s, const Vec3& p) const;

  const SegmentShape& segment(Segment s) const { return segments_[std::size_t(index(s))]; }
  Box bounds() const;

  // Branches hanging off the torso, each a chain from the torso outwards.
  static const std::vector<std::vector<Segment>>& chains();

private:
  void finish();
  double segmentValue(const SegmentShape& seg, const Vec3& p, double cutoff) const;
  std::array<SegmentShape, segmentCount> segments_;
  std::vector<Box> chainBoxes_;
};

} // namespace mensura::synth
