#pragma once
// Whether a predicted body is still "human" by the two tests of issue 5: its projection onto the
// PCA shape space lies past l standard deviations along some component, or its roughness (the
// Laplacian energy of core/model/Roughness.h) exceeds the roughest training mesh by more than
// 20%. Feature analysis and stage 1 clamp at l, so for them only roughness can fail; stage 2
// and the SGPLVM are not clamped. Made once per model; check() is const and thread-safe.

#include "core/mesh/MeshTopology.h"
#include "core/model/Model.h"

namespace mensura::eval {

struct ShapeSpaceVerdict {
  double largestWeight = 0.0; // max_i |W_i / sd_i| of the projection
  double roughness = 0.0;     // Laplacian energy, mm^2
  bool pastL = false;
  bool tooRough = false;
  bool outside() const { return pastL || tooRough; }
};

class ShapeSpaceCheck {
public:
  // model: in, kept by reference (must outlive the check);
  // roughnessFactor: in, the allowed multiple of model.maxTrainingRoughness.
  explicit ShapeSpaceCheck(const Model& model, double roughnessFactor = 1.2);
  // vertices: in, a body of the model's topology; l: in, > 0, the clamp of the prediction.
  ShapeSpaceVerdict check(const Vertices& vertices, double l) const;
  double roughnessLimit() const { return roughnessLimit_; }

private:
  const Model& model_;
  MeshTopology topology_;
  double roughnessLimit_;
};

} // namespace mensura::eval
