#include "core/eval/ShapeSpaceCheck.h"

#include "core/model/Roughness.h"
#include "core/model/ShapeSpace.h"

#include <stdexcept>

namespace mensura::eval {

ShapeSpaceCheck::ShapeSpaceCheck(const Model& model, double roughnessFactor, double varianceShare)
    : model_(model), topology_(model.faces, model.vertexCount()),
      roughnessLimit_(roughnessFactor * model.maxTrainingRoughness()),
      checked_(componentsCarrying(model.shapeSpace.sd, varianceShare)) {
  if (!(roughnessFactor > 0.0))
    throw std::invalid_argument("ShapeSpaceCheck: the roughness factor must be positive");
}

ShapeSpaceVerdict ShapeSpaceCheck::check(const Vertices& vertices, double l) const {
  if (!(l > 0.0)) throw std::invalid_argument("ShapeSpaceCheck: l must be positive");
  ShapeSpaceVerdict v;
  const Eigen::VectorXd z = weightsOfShape(model_.shapeSpace, vertices)
                                .head(checked_)
                                .cwiseQuotient(model_.shapeSpace.sd.head(checked_));
  v.largestWeight = z.size() > 0 ? z.cwiseAbs().maxCoeff() : 0.0;
  v.roughness = laplacianEnergy(topology_, vertices);
  // The clamp puts weights at exactly l, and predictions rebuild the shape from a float basis
  // (core/model/ScaledBasis, relative rounding ~1e-7): neither may count as past l.
  v.pastL = v.largestWeight > l * (1.0 + 1e-5);
  v.tooRough = v.roughness > roughnessLimit_;
  return v;
}

} // namespace mensura::eval
