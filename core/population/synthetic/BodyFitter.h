#pragma once
// Makes a subject that HAS given measurements: targets (ANSUR II columns: stature, crotch
// height, chest/waist/buttock/neck/thigh/calf/biceps/... circumferences, segment lengths,
// station heights) and shape factors (section aspect ratios, morph amounts) go in; the
// fitter sets the body parameters (skeleton, segment lengths, per-station section scales, limb
// abduction), builds the subject with BodyDeformer, measures it with the template's fit set
// and corrects the parameters by fixed-point steps until the measurements match. Limbs are
// moved apart when they come too close to the torso or to each other. Made once per template;
// fit() is const and thread-safe.

#include "core/measure/Measurer.h"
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
  double armAbduction = 0.0;       // degrees added to the template's
  double legSpread = 0.0;          // mm the knees and ankles moved apart
};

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
  // Moves arms out and legs apart where they come too close; returns whether it moved any.
  bool separateLimbs(Parameters& p, const Vertices& v) const;

  const BodyTemplate& t_;
  BodyDeformer deformer_;
  Measurer measurer_;
  std::shared_ptr<const Geometry> g_;
};

} // namespace mensura::synth
