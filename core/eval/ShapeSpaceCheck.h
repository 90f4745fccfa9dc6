#pragma once
// Whether a predicted body is still "human" by two tests (docs/evaluation.md): its projection onto the
// PCA shape space lies past l standard deviations along some component, or its roughness (the
// Laplacian energy of core/model/Roughness.h) exceeds the roughest training mesh by more than
// 20%. Feature analysis and stage 1 clamp at l, so for them only roughness can fail; stage 2
// and the SGPLVM are not clamped.
//
// The projection test looks at the leading components that carry `varianceShare` of the shape
// variance (99.9% by default), not at all of them. The trailing components of a model trained on
// n subjects have tiny standard deviations (on the MakeHuman set, component 100 has 1/50000 of
// the first one's), so a one-millimetre local correction of stage 2, which is not in the PCA span
// at all, projects onto them as "dozens of standard deviations" although the body's shape is
// unchanged. Those components describe almost nothing of a body; the leading ones are the shape.
// Made once per model; check() is const and thread-safe.

#include "core/mesh/MeshTopology.h"
#include "core/model/Model.h"

namespace mensura::eval {

struct ShapeSpaceVerdict {
  double largestWeight = 0.0; // max_i |W_i / sd_i| of the projection over the checked components
  double roughness = 0.0;     // Laplacian energy, mm^2
  bool pastL = false;
  bool tooRough = false;
  bool outside() const { return pastL || tooRough; }
};

class ShapeSpaceCheck {
public:
  // model:           in, kept by reference (must outlive the check);
  // roughnessFactor: in, > 0, the allowed multiple of model.maxTrainingRoughness();
  // varianceShare:   in, (0, 1], the leading components whose weights are checked against l.
  // Throws std::invalid_argument for a factor or share out of range.
  explicit ShapeSpaceCheck(const Model& model, double roughnessFactor = 1.2,
                           double varianceShare = 0.999);
  // vertices: in, a body of the model's topology; l: in, > 0, the clamp of the prediction.
  ShapeSpaceVerdict check(const Vertices& vertices, double l) const;
  double roughnessLimit() const { return roughnessLimit_; }
  int checkedComponents() const { return checked_; }

private:
  const Model& model_;
  MeshTopology topology_;
  double roughnessLimit_;
  int checked_;
};

} // namespace mensura::eval
