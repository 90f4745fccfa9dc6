#include "core/eval/MethodSuite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mensura::eval {
namespace {

bool has(const std::vector<Method>& methods, Method m) {
  return std::find(methods.begin(), methods.end(), m) != methods.end();
}

} // namespace

MethodSuite::MethodSuite(std::shared_ptr<const Model> model, std::vector<Method> methods,
                         std::shared_ptr<const SgplvmBodyPredictor> sgplvm, double roughnessFactor)
    : model_(std::move(model)), methods_(std::move(methods)), sgplvm_(std::move(sgplvm)),
      predictor_(model_, has(methods_, Method::Full)),
      measurer_(model_->faces, model_->measurementSet),
      composites_(model_->faces, model_->measurementSet), check_(*model_, roughnessFactor) {
  if (methods_.empty()) throw std::invalid_argument("MethodSuite: no method");
  if (has(methods_, Method::Sgplvm) && !sgplvm_)
    throw std::invalid_argument("MethodSuite: sgplvm asked for without a trained SGPLVM");
}

std::vector<MethodOutcome> MethodSuite::run(const Targets& targets,
                                            const PredictionParameters& parameters,
                                            const Vertices* truth,
                                            const SurfaceDistance* truthSurface,
                                            bool keepVertices) const {
  if ((truth == nullptr) != (truthSurface == nullptr))
    throw std::invalid_argument("MethodSuite: a truth needs its surface, and the other way round");
  const int m = model_->measurementCount();
  // One predictor run, as deep as the deepest asked method.
  std::optional<PredictionResult> prediction;
  if (has(methods_, Method::FeatureAnalysis) || has(methods_, Method::Pca) ||
      has(methods_, Method::Full)) {
    PredictionParameters p = parameters;
    p.method = has(methods_, Method::Full) ? mensura::Method::Full
               : has(methods_, Method::Pca) ? mensura::Method::Pca
                                            : mensura::Method::FeatureAnalysis;
    prediction = predictor_.predict(targets, p);
  }

  std::vector<MethodOutcome> outcomes;
  for (const Method method : methods_) {
    MethodOutcome o;
    o.method = method;
    o.achieved.resize(m);
    const Vertices* body = nullptr;
    Vertices sgplvmBody;
    if (method == Method::Sgplvm) {
      const auto start = std::chrono::steady_clock::now();
      sgplvmBody = sgplvm_->predict(targets);
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      o.achieved = measurer_.measureAll(sgplvmBody);
      body = &sgplvmBody;
    } else {
      const PredictionResult& r = *prediction;
      const double fa = r.featureAnalysis.milliseconds / 1000.0,
                   s1 = r.stage1.milliseconds / 1000.0, s2 = r.stage2.milliseconds / 1000.0;
      for (int i = 0; i < m; ++i) {
        const MeasurementOutcome& mo = r.measurements[std::size_t(i)];
        o.achieved(i) = method == Method::FeatureAnalysis ? mo.afterFeatureAnalysis
                        : method == Method::Pca           ? mo.afterStage1
                                                          : mo.achieved;
      }
      body = method == Method::FeatureAnalysis ? &r.featureAnalysisVertices
             : method == Method::Pca           ? &r.stage1Vertices
                                               : &r.vertices;
      o.seconds = method == Method::FeatureAnalysis ? fa
                  : method == Method::Pca           ? fa + s1
                                                    : fa + s1 + s2;
    }
    o.absoluteErrors.assign(std::size_t(m), std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < m; ++i)
      if (const auto& t = targets[std::size_t(i)])
        o.absoluteErrors[std::size_t(i)] = std::abs(o.achieved(i) - *t);
    if (truth) {
      const auto parts = composites_.errors(*body, *truth);
      for (int i = 0; i < m; ++i)
        if (parts[std::size_t(i)] && targets[std::size_t(i)])
          o.absoluteErrors[std::size_t(i)] = *parts[std::size_t(i)];
      o.vertexError = summariseDistances(truthSurface->signedDistances(*body));
    }
    o.verdict = check_.check(*body, parameters.l);
    if (keepVertices) o.vertices = *body;
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

} // namespace mensura::eval
