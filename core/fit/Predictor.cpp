#include "core/fit/Predictor.h"

#include "core/fit/MeasurementEnergy.h"
#include "core/fit/ShapeSpaceFit.h"
#include "core/fit/SmoothnessEnergy.h"
#include "core/fit/SmoothnessSolver.h"
#include "core/fit/VertexFit.h"
#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/model/FeatureAnalysis.h"
#include "core/model/FeatureAnalysisShape.h"
#include "core/model/MeasurementInference.h"
#include "core/model/ScaledBasis.h"
#include "core/model/ShapeSpace.h"

#include <chrono>
#include <limits>
#include <ctime>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace mensura {

struct Predictor::Impl {
  std::shared_ptr<const Model> model;
  Measurer measurer;
  MeshTopology topology;
  SmoothnessEnergy smoothness;
  mutable std::once_flag solverOnce;
  mutable std::unique_ptr<SmoothnessSolver> solver;
  ScaledBasis scaled; // A diag(sd), row-major: stage 1 gathers its rows, shapeOf multiplies
  FeatureAnalysisShape featureAnalysisShape; // measurements to vertices, composed through scaled

  explicit Impl(std::shared_ptr<const Model> m)
      : model(std::move(m)), measurer(model->faces, model->measurementSet),
        topology(model->faces, model->vertexCount()), smoothness(topology),
        scaled(scaledBasis(model->shapeSpace)), featureAnalysisShape(*model, scaled) {}

  Vertices shapeOf(const Eigen::VectorXd& z) const {
    return shapeFromNormalised(model->shapeSpace, scaled, z);
  }

  const SmoothnessSolver& smoothnessSolver() const {
    std::call_once(solverOnce, [this] { solver = std::make_unique<SmoothnessSolver>(smoothness); });
    return *solver;
  }

  PredictionResult predict(const Targets& targets, const PredictionParameters& parameters,
                           const ProgressCallback& progress,
                           const CancellationToken& cancel) const;
};

namespace {

using Clock = std::chrono::steady_clock;
// CPU time of the calling thread, in ms.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void checkParameters(const PredictionParameters& p) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(p.l > 0.0) || !std::isfinite(p.l)) fail("l must be a positive number");
  if (!(p.lambda >= 0.0 && p.lambda < 1.0)) fail("lambda must be in [0, 1)");
  if (p.s < 1) fail("s must be at least 1");
  if (p.maxIterations < 0) fail("the iteration limit must not be negative");
  if (!(p.gradientTolerance >= 0.0) || !(p.relativeEnergyTolerance >= 0.0) ||
      !(p.lengthTolerance >= 0.0) || !(p.misfitShare >= 0.0))
    fail("the tolerances must not be negative");
  if (p.stage1MeshInterval < 0) fail("the stage-1 mesh interval must not be negative");
}

// Every measurement linearised at one shape: the report's values, the next stage's first
// linearisation and, for the given ones, E_m with its targets, which decides whether a stage's
// result is kept.
struct Measured {
  std::vector<Linearisation> linearisations; // all measurements, model order
  Eigen::VectorXd values;
  // Sum over the given targets of (value - target)^2, mm^2: the misfit by which a stage must do
  // at least as well as the one before. Not E_m, which weighs a measurement by the square of
  // its segments' lengths, so that a stature 0.1 mm closer outweighed an arm girth (a
  // composite of short path segments) 200 mm off on the built-in population.
  double misfit = 0.0;
};

} // namespace

PredictionResult Predictor::Impl::predict(const Targets& targets,
                                          const PredictionParameters& parameters,
                                          const ProgressCallback& progress,
                                          const CancellationToken& cancel) const {
  const Model& m = *model;
  const int count = m.measurementCount();
  if (static_cast<int>(targets.size()) != count)
    throw std::invalid_argument("predict: " + std::to_string(targets.size()) +
                                " targets given, the model has " + std::to_string(count) +
                                " measurements");
  std::vector<int> given;
  std::vector<double> givenValues;
  for (int i = 0; i < count; ++i)
    if (const auto& t = targets[std::size_t(i)]) {
      if (!std::isfinite(*t) || *t <= 0.0)
        throw std::invalid_argument("predict: the target of '" +
                                    m.measurementSet.measurements[std::size_t(i)].name +
                                    "' must be a positive number");
      given.push_back(i);
      givenValues.push_back(*t);
    }
  checkParameters(parameters);
  TerminationCriteria criteria{parameters.maxIterations, parameters.gradientTolerance,
                               parameters.relativeEnergyTolerance};
  criteria.lengthTolerance = parameters.lengthTolerance;
  criteria.misfitShare = parameters.misfitShare;
  const ShapeSpace& space = m.shapeSpace;

  PredictionResult result;
  result.method = parameters.method;
  result.measurements.resize(std::size_t(count));
  const auto report = [&](Stage stage, int relinearisation, int iteration, double energy,
                          std::shared_ptr<const Vertices> vertices, bool finished) {
    if (!progress) return;
    progress(Progress{stage, relinearisation, iteration, energy, std::move(vertices), finished});
  };
  const auto energyOf = [&](const std::vector<Linearisation>& all, const Vertices& at) {
    std::vector<Linearisation> lins;
    lins.reserve(given.size());
    for (const int i : given)
      lins.push_back(all[std::size_t(i)]);
    return MeasurementEnergy(lins, givenValues, at);
  };
  const auto linearise = [&](const Vertices& at) {
    std::vector<Linearisation> all(given.empty() ? 0 : std::size_t(given.back()) + 1);
    for (const int i : given)
      all[std::size_t(i)] = measurer.linearise(i, at);
    return energyOf(all, at);
  };
  const auto measure = [&](const Vertices& at) {
    Measured out;
    out.values.resize(count);
    for (int i = 0; i < count; ++i) {
      out.linearisations.push_back(measurer.linearise(i, at));
      out.values(i) = out.linearisations.back().value;
    }
    for (std::size_t g = 0; g < given.size(); ++g)
      out.misfit += std::pow(out.values(given[g]) - givenValues[g], 2);
    return out;
  };

  // Feature analysis (§3.3): infer the unset measurements, W = B P, clamp at l.
  cancel.throwIfCancelled();
  auto start = Clock::now();
  double cpuStart = threadCpuMs();
  const InferredMeasurements inferred = inferMeasurements(m.measurementStatistics, targets);
  const Eigen::VectorXd unclamped = normalisedWeights(m.featureAnalysis, inferred.values);
  Eigen::VectorXd z = clampWeights(unclamped, parameters.l);
  auto shape = std::make_shared<const Vertices>(
      featureAnalysisShape.shape(scaled, inferred.values, unclamped, z));
  const Measured fa = measure(*shape);
  for (int i = 0; i < count; ++i) {
    MeasurementOutcome& o = result.measurements[std::size_t(i)];
    o.target = inferred.values(i);
    o.inferred = inferred.inferred[std::size_t(i)];
    o.afterFeatureAnalysis = o.afterStage1 = o.achieved = fa.values(i);
  }
  result.featureAnalysisVertices = *shape;
  result.featureAnalysis.milliseconds = millisecondsSince(start);
  result.featureAnalysis.cpuMilliseconds = threadCpuMs() - cpuStart;
  result.featureAnalysis.misfit = fa.misfit;
  report(Stage::FeatureAnalysis, 0, 0, 0.0, shape, true);

  const bool fit = !given.empty();
  const Measured* previous = &fa;
  // Stage 1 (§4.1): E_m over the normalised weights, relinearised s times, within |z| <= l.
  Measured stage1;
  if (parameters.method != Method::FeatureAnalysis && fit) {
    start = Clock::now();
    cpuStart = threadCpuMs();
    const Eigen::VectorXd zFa = z;
    Vertices current = *shape;
    int iterations = 0;
    double stage1Energy = 0.0;
    const double bound = parameters.stage1WithinBounds
                             ? parameters.l
                             : std::numeric_limits<double>::infinity();
    for (int r = 0; r < parameters.s; ++r) {
      cancel.throwIfCancelled();
      const MeasurementEnergy energy =
          r == 0 ? energyOf(fa.linearisations, current) : linearise(current);
      const ShapeSpaceFit stage(space, scaled, energy);
      TerminationCriteria stop = criteria;
      stop.negligibleEnergy = energy.negligibleValue(parameters.relativeEnergyTolerance);
      const MinimiserReport done = stage.minimise(
          z, stop, bound, [&](int iteration, const Eigen::VectorXd& at, double e) {
            cancel.throwIfCancelled();
            if (progress && parameters.stage1MeshInterval > 0 &&
                iteration % parameters.stage1MeshInterval == 0)
              shape = std::make_shared<const Vertices>(shapeOf(at));
            report(Stage::Stage1, r, iteration, e, shape, false);
          });
      iterations += done.iterations;
      stage1Energy = done.energy;
      if (r + 1 < parameters.s) current = shapeOf(z);
    }
    z = clampWeights(z, parameters.l); // the paper's clamp (§4.1); a no-op within the bounds
    shape = std::make_shared<const Vertices>(shapeOf(z));
    stage1 = measure(*shape);
    // Kept only if it fits the targets at least as well as feature analysis did.
    if (stage1.misfit > fa.misfit) {
      result.stage1.rejected = true;
      z = zFa;
      shape = std::make_shared<const Vertices>(result.featureAnalysisVertices);
      stage1 = fa;
    }
    previous = &stage1;
    result.stage1.iterations = iterations;
    result.stage1.finalEnergy = stage1Energy;
    result.stage1.misfit = stage1.misfit;
    result.stage1.milliseconds = millisecondsSince(start);
    result.stage1.cpuMilliseconds = threadCpuMs() - cpuStart;
    report(Stage::Stage1, parameters.s - 1, iterations, result.stage1.finalEnergy, shape, true);
  }
  result.stage1Vertices = *shape;
  if (parameters.method != Method::FeatureAnalysis)
    for (int i = 0; i < count; ++i)
      result.measurements[std::size_t(i)].afterStage1 =
          result.measurements[std::size_t(i)].achieved = previous->values(i);

  // Stage 2 (§4.2): (1 - lambda) E_m + lambda E_s over the vertices, relinearised s times.
  if (parameters.method == Method::Full && fit) {
    start = Clock::now();
    cpuStart = threadCpuMs();
    const SmoothnessSolver* solver = parameters.stage2Solver == Stage2Solver::GaussNewton
                                         ? &smoothnessSolver()
                                         : nullptr;
    const Vertices reference = *shape;
    Vertices x = reference;
    int iterations = 0;
    double stage2Energy = 0.0;
    for (int r = 0; r < parameters.s; ++r) {
      cancel.throwIfCancelled();
      const MeasurementEnergy energy =
          r == 0 ? energyOf(previous->linearisations, x) : linearise(x);
      const VertexFit stage(topology, smoothness, solver, energy, reference, parameters.lambda);
      const auto observer = [&](int iteration, const Eigen::VectorXd& at, double e) {
        cancel.throwIfCancelled();
        if (!progress) return;
        auto v = std::make_shared<Vertices>(at.size() / 3, 3);
        asShapeVector(*v) = at;
        shape = std::move(v);
        report(Stage::Stage2, r, iteration, e, shape, false);
      };
      TerminationCriteria stop = criteria;
      stop.negligibleEnergy = (1.0 - parameters.lambda) *
                              energy.negligibleValue(parameters.relativeEnergyTolerance);
      const MinimiserReport done =
          solver ? stage.minimiseGaussNewton(x, stop, observer, cancel)
                 : stage.minimiseLbfgs(x, stop, observer);
      iterations += done.iterations;
      stage2Energy = done.energy;
    }
    Measured final = measure(x);
    // Kept only if it fits the targets at least as well as the stage-1 shape.
    if (final.misfit > previous->misfit) {
      result.stage2.rejected = true;
      x = reference;
      final = *previous;
    }
    shape = std::make_shared<const Vertices>(std::move(x));
    result.stage2.iterations = iterations;
    result.stage2.finalEnergy = stage2Energy;
    result.stage2.misfit = final.misfit;
    result.stage2.milliseconds = millisecondsSince(start);
    result.stage2.cpuMilliseconds = threadCpuMs() - cpuStart;
    for (int i = 0; i < count; ++i)
      result.measurements[std::size_t(i)].achieved = final.values(i);
    report(Stage::Stage2, parameters.s - 1, iterations, result.stage2.finalEnergy, shape, true);
  }
  result.vertices = *shape;
  // Shapes of the shape space are their own projection (up to the basis' float rounding).
  result.mahalanobis = parameters.method == Method::Full && fit
                           ? normalisedOfShape(space, scaled, result.vertices).norm()
                           : z.norm();
  return result;
}

Predictor::Predictor(std::shared_ptr<const Model> model, bool prepareStage2) {
  if (!model) throw std::invalid_argument("Predictor: no model");
  impl_ = std::make_unique<Impl>(std::move(model));
  if (prepareStage2) impl_->smoothnessSolver();
}
Predictor::~Predictor() = default;
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;

const Model& Predictor::model() const {
  return *impl_->model;
}

PredictionResult Predictor::predict(const Targets& targets, const PredictionParameters& parameters,
                                    const ProgressCallback& progress,
                                    const CancellationToken& cancel) const {
  return impl_->predict(targets, parameters, progress, cancel);
}

PredictionResult predictOnce(std::shared_ptr<const Model> model, const Targets& targets,
                             const PredictionParameters& parameters) {
  const bool gaussNewton =
      parameters.method == Method::Full && parameters.stage2Solver == Stage2Solver::GaussNewton;
  return Predictor(std::move(model), gaussNewton).predict(targets, parameters);
}

} // namespace mensura
