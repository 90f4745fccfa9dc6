#pragma once
// Does a body look like a person? A body that meets its measurements can still be wrong to
// the eye: a fin pulled out to stretch a hull, a surface passing through itself, legs of two
// lengths, a neck swallowed by the shoulders. Each is judged against what the model's own
// training bodies are (PlausibilityReference), so that the judgement follows the population.
// Made once per model; assess() is const and thread-safe.

#include "core/measure/MeasurementDefect.h"
#include "core/mesh/MeshTopology.h"
#include "core/model/Model.h"
#include "core/model/ScaledBasis.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mensura {

// One test a body passes or fails; `detail` says by how much, for reports.
struct PlausibilityCheck {
  std::string name; // "self-intersections", "fins", "roughness", "legs of equal length", ...
  bool passed = true;
  std::string detail;
};

struct Plausibility {
  int selfIntersections = 0;      // pairs of triangles that cut each other
  double largestEdgeStretch = 0;  // max over edges of length / the mean body's
  double finRatio = 0;            // max over vertices of bend / the training bodies' largest
  int finVertex = -1;             // where
  double roughness = 0;           // Laplacian energy, mm^2
  double roughnessPercentile = 0; // share of training bodies smoother, 0-100; above 100 when
                                  // rougher than all: 100 x roughness / the roughest's
  double leadingMahalanobis = 0;  // |z| over the leading components of the projection
  double mahalanobisPercentile = 0; // share of training bodies nearer the mean, 0-100
  std::vector<PlausibilityCheck> checks;

  bool plausible() const; // every check passed
  // The names of the failed checks with their details, "fins (2.3 x ...)", for messages.
  std::vector<std::string> failures() const;
};

class PlausibilityJudge {
public:
  // Limits, as multiples of what the training bodies reach.
  static constexpr double kFinRatio = 2.0;       // a vertex bent twice as sharply as any training
                                                 // body's there
  static constexpr double kRoughnessRatio = 1.2; // rougher than the roughest by 20 %
  static constexpr double kLimbLengthShare = 0.02; // left and right limbs within 2 %

  // model: in, kept by reference (must outlive the judge); basis: in, scaledBasis(model's
  // shape space), kept by reference.
  PlausibilityJudge(const Model& model, const ScaledBasis& basis);

  // vertices: in, a body of the model's topology; values, defects: in, its measurements in
  // model order (Measurer::linearise's value and defect), for the anatomical checks.
  Plausibility assess(const Vertices& vertices, const Eigen::VectorXd& values,
                      const std::vector<MeasurementDefect>& defects) const;

private:
  void anatomicalChecks(const Vertices& vertices, const Eigen::VectorXd& values,
                        Plausibility& out) const;

  const Model& model_;
  const ScaledBasis& basis_;
  MeshTopology topology_;
  Eigen::VectorXd meanEdgeLength_; // per topology edge, on the mean body
  double bendFloor_ = 0.0;         // bends below it are never fins (mm)
};

} // namespace mensura
