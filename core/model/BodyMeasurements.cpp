#include "core/model/BodyMeasurements.h"

#include <cctype>

namespace mensura {

const std::vector<BodyMeasurementInfo>& bodyMeasurementCatalogue() {
  using G = MeasurementGroup;
  using K = MeasurementKind;
  static const std::vector<BodyMeasurementInfo> catalogue{
      // Heights (vertical, from the floor), as ISO 7250 4.1.2 and ANSUR II (99), (27).
      {"stature", "Stature", G::Heights, K::Height, "stature", false,
       "Vertical distance from the floor to the top of the head (vertex).",
       "height", "stature", {"body height"}},
      {"crotch_height", "Crotch height (inseam)", G::Heights, K::Height, "crotchheight", false,
       "Vertical distance from the floor to the crotch.",
       "inside leg length", "crotch height", {"inseam", "inside leg"}},

      // The paper's 14 Euclidean lengths, between landmarks.
      {"foot_length_left", "Foot length, left", G::Lengths, K::Euclidean, "footlength", true,
       "Heel (pternion) to the tip of the longest toe (acropodion), left foot.",
       "foot length", "foot length"},
      {"foot_length_right", "Foot length, right", G::Lengths, K::Euclidean, "footlength", true,
       "Heel (pternion) to the tip of the longest toe (acropodion), right foot.",
       "foot length", "foot length"},
      {"lower_leg_length_left", "Lower leg length, left", G::Lengths, K::Euclidean, "", true,
       "Knee (lateral femoral epicondyle) to ankle (lateral malleolus), left."},
      {"lower_leg_length_right", "Lower leg length, right", G::Lengths, K::Euclidean, "", true,
       "Knee (lateral femoral epicondyle) to ankle (lateral malleolus), right."},
      {"upper_leg_length_left", "Upper leg length, left", G::Lengths, K::Euclidean, "", true,
       "Hip (trochanterion) to knee (lateral femoral epicondyle), left."},
      {"upper_leg_length_right", "Upper leg length, right", G::Lengths, K::Euclidean, "", true,
       "Hip (trochanterion) to knee (lateral femoral epicondyle), right."},
      {"upper_body_length", "Upper body length", G::Lengths, K::Euclidean, "", true,
       "Cervicale (C7) to the crotch level on the back midline."},
      {"shoulder_neck_length_left", "Shoulder-neck distance, left", G::Lengths, K::Euclidean,
       "shoulderlength", true, "Neck (trapezius point) to the left acromion.",
       "shoulder length", ""},
      {"shoulder_neck_length_right", "Shoulder-neck distance, right", G::Lengths, K::Euclidean,
       "shoulderlength", true, "Neck (trapezius point) to the right acromion.",
       "shoulder length", ""},
      {"upper_arm_length_left", "Upper arm length, left", G::Lengths, K::Euclidean,
       "acromionradialelength", true, "Acromion to radiale (elbow), left.",
       "upper arm length", ""},
      {"upper_arm_length_right", "Upper arm length, right", G::Lengths, K::Euclidean,
       "acromionradialelength", true, "Acromion to radiale (elbow), right.",
       "upper arm length", ""},
      {"lower_arm_length_left", "Lower arm length, left", G::Lengths, K::Euclidean,
       "radialestylionlength", true, "Radiale (elbow) to stylion (wrist), left."},
      {"lower_arm_length_right", "Lower arm length, right", G::Lengths, K::Euclidean,
       "radialestylionlength", true, "Radiale (elbow) to stylion (wrist), right."},
      {"head_neck_length", "Head-neck distance", G::Lengths, K::Euclidean, "", true,
       "Top of the head (vertex) to cervicale (C7)."},
      {"arm_length", "Arm length (sleeve outseam)", G::Lengths, K::Euclidean, "sleeveoutseam",
       false, "Straight-line distance from the right acromion to the right stylion.",
       "arm length", "", {"sleeve outseam"}},

      // Circumferences: convex hull of a plane slice of one body part, or sums of geodesics.
      {"head_circumference", "Head circumference", G::Circumferences, K::Circumference,
       "headcircumference", true, "Maximum horizontal girth of the head above the brow ridges.",
       "head girth", "head circumference"},
      {"neck_circumference", "Neck circumference", G::Circumferences, K::Circumference,
       "neckcircumference", false,
       "Girth of the neck at the Adam's apple (infrathyroid), "
       "perpendicular to the neck axis.",
       "neck girth", "neck circumference"},
      {"chest_circumference", "Chest circumference", G::Circumferences, K::Circumference,
       "chestcircumference", true,
       "Maximum horizontal girth of the chest at the level of chest point, anterior.",
       "chest girth", "chest circumference", {"bust girth"}},
      {"waist_circumference", "Waist circumference (omphalion)", G::Circumferences,
       K::Circumference, "waistcircumference", true,
       "Horizontal girth of the torso at the navel (omphalion).",
       "waist girth", "waist circumference"},
      {"buttock_circumference", "Hip (buttock) circumference", G::Circumferences, K::Circumference,
       "buttockcircumference", true,
       "Horizontal girth of the trunk at the most protruding point of the buttocks.",
       "hip girth", "", {"hip circumference", "seat girth"}},
      {"thigh_circumference", "Thigh circumference", G::Circumferences, K::Circumference,
       "thighcircumference", false,
       "Girth of the right thigh at the gluteal furrow, perpendicular to the thigh axis.",
       "thigh girth", "thigh circumference"},
      {"calf_circumference", "Calf circumference", G::Circumferences, K::Circumference,
       "calfcircumference", false, "Maximum horizontal girth of the right calf.",
       "calf girth", "calf circumference"},
      {"biceps_circumference", "Biceps circumference", G::Circumferences, K::Circumference,
       "bicepscircumferenceflexed", false,
       "Girth of the right upper arm at the biceps, perpendicular to the arm axis (ANSUR takes "
       "it flexed).",
       "upper arm girth", ""},
      {"wrist_circumference", "Wrist circumference", G::Circumferences, K::Circumference,
       "wristcircumference", false,
       "Girth of the right wrist at the stylion, perpendicular to the forearm axis.",
       "wrist girth", "wrist circumference"},
      {"knee_circumference_left", "Knee circumference, left", G::Circumferences, K::Composite, "",
       true, "Four geodesics around the left knee at mid-patella (paper §5.3).",
       "knee girth", ""},
      {"knee_circumference_right", "Knee circumference, right", G::Circumferences, K::Composite, "",
       true, "Four geodesics around the right knee at mid-patella (paper §5.3).",
       "knee girth", ""},
      {"arm_circumference_left", "Arm circumference, left", G::Circumferences, K::Composite, "",
       true, "Four geodesics around the left upper arm at mid-length (paper §5.3)."},
      {"arm_circumference_right", "Arm circumference, right", G::Circumferences, K::Composite, "",
       true, "Four geodesics around the right upper arm at mid-length (paper §5.3)."},

      // Breadths.
      {"biacromial_breadth", "Biacromial (shoulder) breadth", G::Breadths, K::Euclidean,
       "biacromialbreadth", false, "Straight-line distance between the two acromia.",
       "", "biacromial breadth", {"shoulder breadth"}},

      // Mass, in kg: the volume inside the body's surface times a density that each population
      // calibrates against ANSUR II's weights (docs/populations.md).
      {"body_mass", "Body weight", G::Mass, K::Mass, "weightkg", false,
       "Body mass: the volume the body's closed surface encloses times the population's mean "
       "body density.",
       "", "body mass (weight)", {"weight", "body weight", "mass"}},
  };
  return catalogue;
}

std::string normalisedMeasurementName(const std::string& text) {
  std::string out;
  bool gap = false;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) && u < 128) {
      if (gap && !out.empty()) out += '_';
      out += static_cast<char>(std::tolower(u));
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

std::vector<const BodyMeasurementInfo*> findByIsoName(const std::string& text) {
  const std::string wanted = normalisedMeasurementName(text);
  std::vector<const BodyMeasurementInfo*> found;
  if (wanted.empty()) return found;
  for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) {
    bool named = normalisedMeasurementName(info.iso8559) == wanted ||
                 normalisedMeasurementName(info.iso7250) == wanted;
    for (const std::string& alias : info.isoAliases)
      named = named || normalisedMeasurementName(alias) == wanted;
    if (named) found.push_back(&info);
  }
  return found;
}

const BodyMeasurementInfo* findBodyMeasurement(const std::string& name) {
  for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue())
    if (info.name == name) return &info;
  return nullptr;
}

} // namespace mensura
