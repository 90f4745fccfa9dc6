#pragma once
// Makes a subject that HAS given measurements: targets (ANSUR II columns: stature, crotch
// height, chest/waist/buttock/neck/thigh/calf/biceps/... circumferences, segment lengths,
// station heights) and shape factors (section aspect ratios, morph amounts) go in; the
// fitter sets the body parameters (skeleton, segment lengths, per-station section scales),
// builds the subject in the one pose all share (below) with BodyDeformer, measures it with the
// template's fit set and corrects the parameters by fixed-point steps until the measurements
// match. Made once per template; fit() is const and thread-safe.

#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/population/synthetic/BodyDeformer.h"

#include <map>
#include <memory>
#include <string>

namespace mensura::synth {

struct BodyTargets {
  // mm, by ANSUR II column (e.g. "stature", "chestcircumference"). Columns the fit set does
  // not measure are ignored; missing ones keep the template's proportion.
  std::map<std::string, double> values;
  // Breadth / depth of the torso at the chest, waist and buttock stations, relative to the
  // template's (1 keeps its proportions).
  double chestAspect = 1.0, waistAspect = 1.0, buttockAspect = 1.0;
  std::array<double, morphCount> morphs{};
};

struct FitReport {
  int iterations = 0;
  double worstRelativeError = 0.0; // over the targets the fit set measures
  std::string worstMeasurement;
  int limbContacts = 0;            // triangle pairs where an arm cuts the trunk or a leg, or
                                   // one leg the other (BodyFitter::limbContacts)
};

// The pose every built-in body stands in, so that the PCA holds shape and not pose: the arms
// turned out by kArmAbductionDegrees from the template's (upper arms 40 degrees from the
// vertical, forearms 36), clear of the trunk down to a +3 SD short heavy man's; the knees
// kLegSpreadMm further apart than the template's and the ankles 1.3 times that, so that a
// +3 SD thigh clears the other.
// The forearms are turned out a further kCarryingAngleDegrees at the elbow (the carrying
// angle), and each elbow is bent or straightened as far as its sleeve outseam asks
// (BodyFitter::Parameters::elbowExtension).
inline constexpr double kArmAbductionDegrees = 25.0;
inline constexpr double kCarryingAngleDegrees = 10.0;
inline constexpr double kLegSpreadMm = 30.0;

class BodyFitter {
public:
  explicit BodyFitter(const BodyTemplate& t); // keeps a reference to t

  // targets: in; report: out, optional. Returns the subject's vertices.
  Vertices fit(const BodyTargets& targets, FitReport* report = nullptr) const;

  const BodyTemplate& bodyTemplate() const { return t_; }
  const Measurer& measurer() const { return measurer_; }

  struct Parameters; // the body parameters being fitted (BodyFitter.cpp)
  struct Geometry;   // what the fit needs to know about the template (BodyFitter.cpp)

private:
  Parameters initialParameters(const BodyTargets& targets) const;
  SubjectPose pose(const Parameters& p) const;
  // One fixed-point step towards the targets; returns the worst relative error before it.
  double correct(Parameters& p, const BodyTargets& targets, const Vertices& v,
                 std::string& worstName) const;
  Eigen::VectorXd driverMeasurements(const Vertices& v) const;
  // Triangle pairs of an arm cutting the trunk or a leg, or of one leg cutting the other.
  int limbContacts(const Vertices& v) const;

  const BodyTemplate& t_;
  BodyDeformer deformer_;
  Measurer measurer_;
  MeshTopology topology_;
  std::shared_ptr<const Geometry> g_;
};

} // namespace mensura::synth
