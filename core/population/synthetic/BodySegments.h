#pragma once
// The segments of the synthetic body: each is one body part (a face set of the template), one
// handle of the deformation that makes subjects from the template, and one group of SDF
// primitives. Left is +x (the body faces +z, up is +y).

#include <array>
#include <string_view>

namespace mensura::synth {

enum class Segment : int {
  Torso,
  Neck,
  Head,
  UpperArmLeft,
  ForearmLeft,
  HandLeft,
  UpperArmRight,
  ForearmRight,
  HandRight,
  ThighLeft,
  LowerLegLeft,
  FootLeft,
  ThighRight,
  LowerLegRight,
  FootRight,
};
inline constexpr int segmentCount = 15;

// Part names as the training set stores them ("upper_arm_left", ...).
inline constexpr std::array<std::string_view, segmentCount> segmentNames{
    "torso",         "neck",           "head",       "upper_arm_left", "forearm_left",
    "hand_left",     "upper_arm_right", "forearm_right", "hand_right",  "thigh_left",
    "lower_leg_left", "foot_left",     "thigh_right", "lower_leg_right", "foot_right"};

inline int index(Segment s) { return static_cast<int>(s); }
inline std::string_view nameOf(Segment s) { return segmentNames[static_cast<std::size_t>(s)]; }

// The same segment on the other side of the body (itself for torso, neck and head).
inline Segment mirrored(Segment s) {
  const int i = index(s);
  if (i >= index(Segment::UpperArmLeft) && i <= index(Segment::HandLeft)) return Segment(i + 3);
  if (i >= index(Segment::UpperArmRight) && i <= index(Segment::HandRight)) return Segment(i - 3);
  if (i >= index(Segment::ThighLeft) && i <= index(Segment::FootLeft)) return Segment(i + 3);
  if (i >= index(Segment::ThighRight) && i <= index(Segment::FootRight)) return Segment(i - 3);
  return s;
}

} // namespace mensura::synth
