#pragma once
// The four contenders of the evaluation behind one call: for one input (targets, and the true
// body when known) it predicts with every asked method and scores each prediction the same way:
// what the body measures, how long it took, whether it left the shape space and, given the
// truth, the signed distance of its vertices from the true surface and the Table-3 errors of the
// composite circumferences. fa, pca and full come from one run of the predictor (its stage
// results), so they see exactly the same stages and are timed by them. Made once per model;
// run() is const and thread-safe.

#include "core/eval/CompositePartErrors.h"
#include "core/eval/Protocol.h"
#include "core/eval/SgplvmBodyPredictor.h"
#include "core/eval/ShapeSpaceCheck.h"
#include "core/eval/SurfaceDistance.h"
#include "core/fit/Predictor.h"
#include "core/measure/Measurer.h"

#include <memory>
#include <optional>
#include <vector>

namespace mensura::eval {

struct MethodOutcome {
  Method method = Method::Full;
  std::vector<double> absoluteErrors; // per measurement |achieved - target|; NaN where unset.
                                      // With a truth, composites use the Table-3 error.
  Eigen::VectorXd achieved;           // per measurement, on the predicted body
  double seconds = 0.0;               // this method's own prediction time
  ShapeSpaceVerdict verdict;
  std::optional<DistanceSummary> vertexError; // with a truth: predicted vertices to true surface
  Vertices vertices;                          // only when asked to keep them
};

class MethodSuite {
public:
  // model: in, shared; methods: in, those to run; sgplvm: in, needed when methods include
  // Method::Sgplvm (else may be null); roughnessFactor: see ShapeSpaceCheck.
  MethodSuite(std::shared_ptr<const Model> model, std::vector<Method> methods,
              std::shared_ptr<const SgplvmBodyPredictor> sgplvm, double roughnessFactor = 1.2);

  const Model& model() const { return *model_; }
  const Measurer& measurer() const { return measurer_; }
  const std::vector<Method>& methods() const { return methods_; }
  const ShapeSpaceCheck& shapeSpaceCheck() const { return check_; }

  // targets: in, per measurement (nullopt = not given; the methods infer it);
  // parameters: in, for fa / pca / full (l, lambda, s); its method is ignored;
  // truth: in, optional true body of the model's topology (then truthSurface too, built on it);
  // keepVertices: in, fill MethodOutcome::vertices.
  // Returns one outcome per method, in methods() order.
  std::vector<MethodOutcome> run(const Targets& targets, const PredictionParameters& parameters,
                                 const Vertices* truth = nullptr,
                                 const SurfaceDistance* truthSurface = nullptr,
                                 bool keepVertices = false) const;

private:
  std::shared_ptr<const Model> model_;
  std::vector<Method> methods_;
  std::shared_ptr<const SgplvmBodyPredictor> sgplvm_;
  Predictor predictor_;
  Measurer measurer_;
  CompositePartErrors composites_;
  ShapeSpaceCheck check_;
};

} // namespace mensura::eval
