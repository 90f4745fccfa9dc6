#include "core/eval/ShapeSpaceCheck.h"

#include "core/model/Roughness.h"
#include "core/model/ShapeSpace.h"

#include <stdexcept>

namespace mensura::eval {

ShapeSpaceCheck::ShapeSpaceCheck(const Model& model, double roughnessFactor)
    : model_(model), topology_(model.faces, model.vertexCount()),
      roughnessLimit_(roughnessFactor * model.maxTrainingRoughness) {}

ShapeSpaceVerdict ShapeSpaceCheck::check(const Vertices& vertices, double l) const {
  if (!(l > 0.0)) throw std::invalid_argument("ShapeSpaceCheck: l must be positive");
  ShapeSpaceVerdict v;
  const Eigen::VectorXd z =
      weightsOfShape(model_.shapeSpace, vertices).cwiseQuotient(model_.shapeSpace.sd);
  v.largestWeight = z.size() > 0 ? z.cwiseAbs().maxCoeff() : 0.0;
  v.roughness = laplacianEnergy(topology_, vertices);
  // The clamp puts weights at exactly l; rounding in the projection must not count as past it.
  v.pastL = v.largestWeight > l * (1.0 + 1e-9);
  v.tooRough = v.roughness > roughnessLimit_;
  return v;
}

} // namespace mensura::eval
