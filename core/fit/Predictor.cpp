#include "core/fit/Predictor.h"

#include "core/common/ThreadCpuTime.h"
#include "core/fit/FoldRepair.h"
#include "core/fit/GirthScaling.h"
#include "core/fit/MassEnergy.h"
#include "core/fit/MeasurementEnergy.h"
#include "core/fit/PredictionParameterTable.h"
#include "core/fit/ShapeSpaceFit.h"
#include "core/fit/SmoothnessEnergy.h"
#include "core/fit/SmoothnessSolver.h"
#include "core/fit/VertexFit.h"
#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/model/FeatureAnalysis.h"
#include "core/model/FeatureAnalysisShape.h"
#include "core/model/LandmarkTriangles.h"
#include "core/model/MeasurementInference.h"
#include "core/model/Plausibility.h"
#include "core/model/ScaledBasis.h"
#include "core/model/ShapeSpace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace mensura {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void checkParameters(const PredictionParameters& p) {
  checkPredictionParameters(p); // the one table of ranges, shared with the CLI, files and GUI
}

// Every measurement linearised at one shape: the report's values, the next stage's first
// linearisation and, for the given ones, the misfit that decides whether a stage is kept.
struct Measured {
  std::vector<Linearisation> linearisations; // all measurements, model order
  Eigen::VectorXd values;
  // Sum over the given targets of (value - target)^2, mm^2 (a mass as its lengthEquivalent, so
  // that kilograms do not add to millimetres): the misfit by which a stage must do
  // at least as well as the one before. Not E_m, which weighs a measurement by the square of
  // its segments' lengths, so that a stature 0.1 mm closer outweighed an arm girth (a
  // composite of short path segments) 200 mm off on the built-in population.
  double misfit = 0.0;
  int defects = 0; // measurements whose value is not what they name (MeasurementDefect)

  bool sound() const { return defects == 0; }
  std::vector<MeasurementDefect> defectList() const {
    std::vector<MeasurementDefect> out;
    for (const Linearisation& l : linearisations)
      out.push_back(l.defect);
    return out;
  }
};

// The checks `body` fails that `start` passes: what a stage broke.
std::vector<std::string> newFailures(const Plausibility& body, const Plausibility& start) {
  std::vector<std::string> out;
  for (const PlausibilityCheck& c : body.checks) {
    if (c.passed) continue;
    const bool failedBefore =
        std::any_of(start.checks.begin(), start.checks.end(),
                    [&](const PlausibilityCheck& s) { return s.name == c.name && !s.passed; });
    if (!failedBefore) out.push_back(c.name + " (" + c.detail + ")");
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items)
    out += (out.empty() ? "" : ", ") + item;
  return out;
}

// What one predict() call's stages share: the given targets and how to measure against them.
struct Call {
  const Model& model;
  const Measurer& measurer;
  const PredictionParameters& parameters;
  const ProgressCallback& progress;
  const CancellationToken& cancel;
  std::vector<int> given;
  std::vector<double> givenValues;
  TerminationCriteria criteria;

  bool fitting() const { return !given.empty(); }

  void report(Stage stage, int relinearisation, int iteration, double energy,
              std::shared_ptr<const Vertices> vertices, bool finished) const {
    if (progress)
      progress(Progress{stage, relinearisation, iteration, energy, std::move(vertices), finished});
  }

  Measured measure(const Vertices& at) const {
    Measured out;
    out.values.resize(model.measurementCount());
    for (int i = 0; i < model.measurementCount(); ++i) {
      out.linearisations.push_back(measurer.linearise(i, at));
      out.values(i) = out.linearisations.back().value;
      if (out.linearisations.back().defect != MeasurementDefect::None) ++out.defects;
    }
    for (std::size_t g = 0; g < given.size(); ++g) {
      const MeasurementDefinition& d = definition(given[g]);
      out.misfit +=
          std::pow(lengthEquivalent(d, out.values(given[g])) - lengthEquivalent(d, givenValues[g]), 2);
    }
    return out;
  }

  const MeasurementDefinition& definition(int i) const {
    return model.measurementSet.measurements[std::size_t(i)];
  }

  // Whether `m` misses a given target by more than its limit (missLimit).
  bool misses(const Measured& m) const {
    for (std::size_t g = 0; g < given.size(); ++g) {
      const MeasurementDefinition& d = definition(given[g]);
      if (std::abs(m.values(given[g]) - givenValues[g]) > missLimit(d, givenValues[g])) return true;
    }
    return false;
  }

  bool weightGiven() const {
    return std::any_of(given.begin(), given.end(), [&](int i) { return definition(i).isMass(); });
  }

  // The term of the given body mass, if one is given (a set defines at most one).
  std::optional<MassEnergy> massEnergy(EnergyWeighting weighting, double stiffness = 1.0) const {
    for (std::size_t g = 0; g < given.size(); ++g)
      if (const auto* mass = std::get_if<MassDefinition>(&definition(given[g]).shape))
        return MassEnergy(model.faces, *mass, givenValues[g], weighting, stiffness);
    return std::nullopt;
  }

  // E_m of the given targets from linearisations of (at least) the given measurements; a mass
  // has no segments and is a term of its own (massEnergy).
  MeasurementEnergy energyOf(const std::vector<Linearisation>& all, const Vertices& at,
                             EnergyWeighting weighting) const {
    std::vector<Linearisation> lins;
    std::vector<double> values;
    for (std::size_t g = 0; g < given.size(); ++g) {
      if (definition(given[g]).isMass()) continue;
      lins.push_back(all[std::size_t(given[g])]);
      values.push_back(givenValues[g]);
    }
    return MeasurementEnergy(lins, values, at, weighting);
  }

  // Relinearises the given measurements at `at`; nullopt when one of them has a defect there,
  // so that no stage optimises a value that is not its measurement.
  std::optional<MeasurementEnergy> relinearise(const Vertices& at, EnergyWeighting weighting) const {
    std::vector<Linearisation> all(std::size_t(given.back()) + 1);
    for (const int i : given) {
      all[std::size_t(i)] = measurer.linearise(i, at);
      if (all[std::size_t(i)].defect != MeasurementDefect::None) return std::nullopt;
    }
    return energyOf(all, at, weighting);
  }
};

// Stage 2's factor on the per-measurement residual of a body mass (see vertexStageWith).
constexpr double kStage2MassStiffness = 14.0;

// Keeps a stage's result only if its shape is sound and fits the targets no worse than the
// stage's start; otherwise says why not, and the caller keeps the start.
bool keep(const Measured& result, const Measured& start, StageReport& report) {
  if (!result.sound() && start.sound())
    report.rejectedBecause = "a girth's slice is not one closed loop of its body part";
  else if (result.misfit > start.misfit)
    report.rejectedBecause = "it fits the given targets worse than its start";
  report.rejected = !report.rejectedBecause.empty();
  return !report.rejected;
}

// A stage's clocks, read when it ends.
struct StageClock {
  Clock::time_point wall = Clock::now();
  double cpu = threadCpuMilliseconds();
  void stop(StageReport& report) const {
    report.milliseconds = millisecondsSince(wall);
    report.cpuMilliseconds = threadCpuMilliseconds() - cpu;
  }
};

} // namespace

struct Predictor::Impl {
  std::shared_ptr<const Model> model;
  Measurer measurer;
  MeshTopology topology;
  SmoothnessEnergy smoothness;
  mutable std::once_flag solverOnce;
  mutable std::unique_ptr<SmoothnessSolver> solver;
  ScaledBasis scaled; // A diag(sd), row-major: stage 1 gathers its rows, shapeOf multiplies
  FeatureAnalysisShape featureAnalysisShape; // measurements to vertices, composed through scaled
  std::optional<PlausibilityJudge> judge;    // absent for a model without its reference
  std::vector<LandmarkTriangle> triangles;   // of the straight-line measurements

  explicit Impl(std::shared_ptr<const Model> m)
      : model(std::move(m)), measurer(model->faces, model->measurementSet),
        topology(model->faces, model->vertexCount()), smoothness(topology),
        scaled(scaledBasis(model->shapeSpace)), featureAnalysisShape(*model, scaled) {
    if (model->plausibility.vertexBend.size() == model->vertexCount()) judge.emplace(*model, scaled);
    triangles = landmarkTriangles(*model);
  }

  Vertices shapeOf(const Eigen::VectorXd& z) const {
    return shapeFromNormalised(model->shapeSpace, scaled, z);
  }

  const SmoothnessSolver& smoothnessSolver() const {
    std::call_once(solverOnce, [this] { solver = std::make_unique<SmoothnessSolver>(smoothness); });
    return *solver;
  }

  // Where the stages pass their work on: the shape, its weights and its measurements.
  struct State {
    Eigen::VectorXd z; // normalised PCA weights (of the shape space part)
    std::shared_ptr<const Vertices> shape;
    Measured measured;
  };

  Plausibility assess(const State& s) const {
    return judge ? judge->assess(*s.shape, s.measured.values, s.measured.defectList())
                 : Plausibility{};
  }

  // Whether a retry's body replaces the current one: it fits the targets better and fails no
  // check the current body passes (each retry is judged against its own start, and a start
  // that already bent too sharply let a sharper fin through). *judged: the plausibility of
  // each where already known.
  bool better(const State& candidate, const std::optional<Plausibility>& candidateJudged,
              const State& current, const std::optional<Plausibility>& currentJudged) const {
    if (!(candidate.measured.misfit < current.measured.misfit)) return false;
    if (!judge) return true;
    return newFailures(candidateJudged ? *candidateJudged : assess(candidate),
                       currentJudged ? *currentJudged : assess(current))
        .empty();
  }

  // Checks the targets and parameters (throws std::invalid_argument), moves targets that
  // cannot close a triangle (into result.adjustedTargets) and sets the call up.
  Call begin(const Targets& targets, const PredictionParameters& parameters,
             const ProgressCallback& progress, const CancellationToken& cancel,
             PredictionResult& result) const;
  PredictionResult predict(const Targets& targets, const PredictionParameters& parameters,
                           const ProgressCallback& progress,
                           const CancellationToken& cancel) const;
  // Predictor::featureAnalysis: begin() and featureAnalysis() alone.
  Vertices featureAnalysisOnly(const Targets& targets,
                               const PredictionParameters& parameters) const;
  // Feature analysis (paper §3.3): infer the unset measurements, W = B P, clamp at l.
  State featureAnalysis(const Call& call, PredictionResult& result) const;
  // Far from the mean, feature analysis's own shape can fold (on a small model the skull into
  // the nape, a heavy thigh into the hanging hand), and every stage after it is judged against
  // that start, so none mends it: its step from the mean body is spread out there
  // (repairFolds), if that breaks nothing. state: in/out. Stage 1 starts from the result.
  void unfoldFeatureAnalysis(const Call& call, State& state) const;
  // Stage 1 (§4.1): E_m over the normalised weights, relinearised s times, within |z| <= l.
  // weighting: in, PerMeasurement (each measurement by its error in mm) or the paper's.
  State shapeSpaceStage(const Call& call, const State& start, StageReport& report,
                        EnergyWeighting weighting) const;
  // Stage 1's result when it makes the body fail a check that feature analysis's passes (a
  // flange around the hips, far out in the shape space): the furthest sound point on the way
  // back to feature analysis's weights, else feature analysis's, with report saying why.
  State guardStage1(const Call& call, const State& start, State result, StageReport& report) const;
  // shapeSpaceStage from feature analysis's shape, then guardStage1 on its result.
  State guardedShapeSpaceStage(const Call& call, const State& featureAnalysisState,
                               StageReport& report, EnergyWeighting weighting) const {
    return guardStage1(call, featureAnalysisState,
                       shapeSpaceStage(call, featureAnalysisState, report, weighting), report);
  }
  // Stage 2 (§4.2): (1 - lambda) E_m + lambda E_s over the vertices, relinearised s times.
  // When its result fails a plausibility check that its start passes (a fin pulled out to
  // stretch a hull), it runs again with stronger smoothness weights (stage2LambdaSchedule),
  // and is rejected if every one breaks the body, or two in turn break it alike. judged: out,
  // the plausibility of the returned shape when the guard assessed it (most calls judge one
  // body: the result).
  State vertexStage(const Call& call, const State& start, StageReport& report,
                    std::optional<Plausibility>& judged) const;
  State vertexStageWith(const Call& call, const State& start, double lambda,
                        StageReport& report) const;
  // The pipeline's stages 1 and 2 as predict() runs them, writing what they did into result.
  // Stage 1 weighs each measurement by its error in mm, guarded; returns its shape.
  State stage1(const Call& call, const State& featureAnalysisState, PredictionResult& result) const;
  // Stage 2 from stage 1's shape, with the retries below where its first weight broke the body
  // (girths scaled, the paper's stage 1, without the weight); returns the final shape. judged:
  // out, its plausibility when the guard assessed it.
  State stage2(const Call& call, State state, const State& featureAnalysisState,
               PredictionResult& result, std::optional<Plausibility>& judged) const;
  // Stage 2 from `start` with each given girth's part first scaled about its slice to meet it
  // (scaleGirths); nullopt when that breaks the body (a girth's loop, or a check `start`
  // passes). report: out, rejected where every weight breaks the scaled body, which is then
  // returned; judged: out, as vertexStage's.
  std::optional<State> girthScaledStage2(const Call& call, const State& start, StageReport& report,
                                         std::optional<Plausibility>& judged) const;
  // girthScaledStage2 from stage 1's shape; replaces state when that fits the targets better.
  // lastResort: out, the scaled body where stage 2 broke it at every weight.
  void retryWithGirthsScaled(const Call& call, const State& stage1State, State& state,
                             PredictionResult& result, std::optional<Plausibility>& judged,
                             std::optional<State>& lastResort) const;
  // Stage 2 again from the paper's stage 1, which meets lengths first, its girths scaled
  // (girthScaledStage2) where that holds; replaces state (and result's stage reports) when that
  // fits the targets better.
  void retryFromPaperStage1(const Call& call, const State& featureAnalysisState, State& state,
                            PredictionResult& result, std::optional<Plausibility>& judged) const;
  // Both stages again without the given weight; replaces state when that fits every target,
  // the weight counted, better.
  void retryWithoutWeight(const Call& call, const State& featureAnalysisState, State& state,
                          PredictionResult& result, std::optional<Plausibility>& judged) const;
};

namespace {
// Each measurement's value at a stage's shape, into result.measurements[].*stage and .achieved.
void recordOutcomes(const Measured& measured, double MeasurementOutcome::*stage,
                    PredictionResult& result) {
  for (std::size_t i = 0; i < result.measurements.size(); ++i) {
    MeasurementOutcome& o = result.measurements[i];
    o.*stage = o.achieved = measured.values(Eigen::Index(i));
    o.defect = measured.linearisations[i].defect;
  }
}
} // namespace

Predictor::Impl::State Predictor::Impl::featureAnalysis(const Call& call,
                                                        PredictionResult& result) const {
  const Model& m = *model;
  Targets targets(std::size_t(m.measurementCount()));
  for (std::size_t g = 0; g < call.given.size(); ++g)
    targets[std::size_t(call.given[g])] = call.givenValues[g];
  const InferredMeasurements inferred = inferMeasurements(m.measurementStatistics, targets);
  const Eigen::VectorXd unclamped = normalisedWeights(m.featureAnalysis, inferred.values);
  State state;
  state.z = clampWeights(unclamped, call.parameters.l);
  state.shape = std::make_shared<const Vertices>(
      featureAnalysisShape.shape(scaled, inferred.values, unclamped, state.z));
  state.measured = call.measure(*state.shape);
  // Far from the population a girth's plane can leave its part; back towards the mean body,
  // whose girths are sound, until every one is a closed loop again.
  for (const double towardsMean : {0.75, 0.5, 0.25, 0.0}) {
    if (state.measured.sound()) break;
    result.featureAnalysis.rejected = true;
    result.featureAnalysis.rejectedBecause =
        "a girth's slice was not one closed loop; the weights were shrunk towards the mean";
    const Eigen::VectorXd z = towardsMean * state.z;
    auto shape = std::make_shared<const Vertices>(shapeOf(z));
    Measured measured = call.measure(*shape);
    if (measured.sound() || towardsMean == 0.0) {
      state = State{z, std::move(shape), std::move(measured)};
      break;
    }
  }
  for (int i = 0; i < m.measurementCount(); ++i) {
    MeasurementOutcome& o = result.measurements[std::size_t(i)];
    o.target = inferred.values(i);
    o.inferred = inferred.inferred[std::size_t(i)];
    o.inferredSd = inferred.sd(i);
  }
  return state;
}

void Predictor::Impl::unfoldFeatureAnalysis(const Call& call, State& state) const {
  const Model& m = *model;
  Vertices mean(m.vertexCount(), 3);
  asShapeVector(mean) = m.shapeSpace.mean;
  auto repaired = std::make_shared<Vertices>(*state.shape);
  // Unchanged where nothing intersects: repairFolds' own test is the only one.
  if (!repairFolds(mean, *repaired, m.faces, topology) || *repaired == *state.shape) return;
  Measured measured = call.measure(*repaired);
  State unfolded{state.z, std::move(repaired), std::move(measured)};
  // No worse in any check, and no sharper where it was too sharp already (mending a fold under
  // the ear bent two men's necks from 2.2 to 3.0 times the training bodies').
  const Plausibility before = assess(state), after = assess(unfolded);
  if (unfolded.measured.sound() && newFailures(after, before).empty() &&
      after.finRatio <= std::max(before.finRatio, PlausibilityJudge::kFinRatio))
    state = std::move(unfolded);
}

Predictor::Impl::State Predictor::Impl::shapeSpaceStage(const Call& call, const State& start,
                                                        StageReport& report,
                                                        EnergyWeighting weighting) const {
  const PredictionParameters& parameters = call.parameters;
  const double bound = parameters.stage1WithinBounds ? parameters.l
                                                     : std::numeric_limits<double>::infinity();
  Eigen::VectorXd z = start.z;
  std::shared_ptr<const Vertices> shape = start.shape;
  std::optional<MeasurementEnergy> energy =
      call.energyOf(start.measured.linearisations, *shape, weighting);
  const std::optional<MassEnergy> mass = call.massEnergy(weighting);
  for (int r = 0; r < parameters.s && energy; ++r) {
    call.cancel.throwIfCancelled();
    const ShapeSpaceFit stage = mass ? ShapeSpaceFit(model->shapeSpace, scaled, *energy, *mass, z)
                                     : ShapeSpaceFit(model->shapeSpace, scaled, *energy);
    TerminationCriteria stop = call.criteria;
    stop.negligibleEnergy = energy->negligibleValue(parameters.relativeEnergyTolerance) +
                            (mass ? mass->negligibleValue(parameters.relativeEnergyTolerance) : 0.0);
    const Eigen::VectorXd before = z;
    const MinimiserReport done = stage.minimise(
        z, stop, bound, [&](int iteration, const Eigen::VectorXd& at, double e) {
          call.cancel.throwIfCancelled();
          if (call.progress && parameters.stage1MeshInterval > 0 &&
              iteration % parameters.stage1MeshInterval == 0)
            shape = std::make_shared<const Vertices>(shapeOf(at));
          call.report(Stage::Stage1, r, iteration, e, shape, false);
        });
    report.iterations += done.iterations;
    report.finalEnergy = done.energy;
    if (r + 1 < parameters.s) {
      energy = call.relinearise(shapeOf(z), weighting);
      // A girth left its loop there: go back towards the last sound weights, to the furthest
      // point where every girth is a loop again, and go on from there (far from the training
      // bodies, a linearisation's minimum is often past where its hulls hold).
      for (double t = 0.5; !energy && t > 0.1; t *= 0.5) {
        const Eigen::VectorXd between = before + t * (z - before);
        energy = call.relinearise(shapeOf(between), weighting);
        if (energy) z = between;
      }
      if (!energy) z = before; // no sound point on the way: keep the last sound weights
    }
  }
  z = clampWeights(z, parameters.l); // the paper's clamp (§4.1); a no-op within the bounds
  State result{z, std::make_shared<const Vertices>(shapeOf(z)), {}};
  result.measured = call.measure(*result.shape);
  return keep(result.measured, start.measured, report) ? result : start;
}

Predictor::Impl::State Predictor::Impl::guardStage1(const Call& call, const State& start,
                                                    State result, StageReport& report) const {
  if (!judge || !call.parameters.stage2Guard || result.shape == start.shape) return result;
  const Plausibility body = assess(result);
  if (body.plausible()) return result;
  const Plausibility before = assess(start);
  std::vector<std::string> broke = newFailures(body, before);
  if (broke.empty()) return result;
  // A fold is local: spread out the step where it folded the surface (FoldRepair.h), and keep
  // the rest of it.
  if (body.selfIntersections > 0) {
    auto repaired = std::make_shared<Vertices>(*result.shape);
    if (repairFolds(*start.shape, *repaired, model->faces, topology)) {
      State unfolded{result.z, std::move(repaired), {}};
      unfolded.measured = call.measure(*unfolded.shape);
      // Wholly plausible, not only no worse than its start: where feature analysis's body
      // already bent too sharply somewhere, part of the step had mended that (23 ANSUR men
      // on the spot check's model came out with fins when this asked for less).
      if (unfolded.measured.sound() && unfolded.measured.misfit <= start.measured.misfit &&
          assess(unfolded).plausible()) {
        report.retriedBecause = "its own result broke the body (" + joined(broke) +
                                "); the step was spread out where it folded the surface";
        return unfolded;
      }
    }
  }
  // From the longest step back: stage 2 meets what stage 1 leaves, and a half step left a
  // woman's waist 22 mm off, further than stage 2 could go without pulling a fin.
  for (const double t : {0.75, 0.5, 0.25}) {
    State between{start.z + t * (result.z - start.z), nullptr, {}};
    between.shape = std::make_shared<const Vertices>(shapeOf(between.z));
    between.measured = call.measure(*between.shape);
    if (!between.measured.sound() || between.measured.misfit > start.measured.misfit) continue;
    if (newFailures(assess(between), before).empty()) {
      report.retriedBecause = "its own result broke the body (" + joined(broke) + "); kept " +
                              std::to_string(int(100 * t)) + " % of its step";
      return between;
    }
  }
  report.rejected = true;
  report.rejectedBecause = "it made the body implausible: " + joined(broke);
  return start;
}

Predictor::Impl::State Predictor::Impl::vertexStage(const Call& call, const State& start,
                                                    StageReport& report,
                                                    std::optional<Plausibility>& judged) const {
  std::optional<Plausibility> startPlausibility; // judged only once a result fails a check
  std::string broke;
  for (const double lambda : stage2LambdaSchedule(call.parameters.lambda)) {
    StageReport attempt;
    State result = vertexStageWith(call, start, lambda, attempt);
    attempt.lambda = lambda;
    attempt.iterations += report.iterations; // the work of every attempt counts
    attempt.retriedBecause = report.retriedBecause;
    report = attempt;
    if (attempt.rejected || !judge || !call.parameters.stage2Guard) {
      judged = attempt.rejected ? startPlausibility : std::nullopt; // the start was kept
      return result; // kept the start, nothing to judge by, or not asked to
    }
    Plausibility plausibility = assess(result);
    if (!plausibility.plausible() && !startPlausibility) startPlausibility = assess(start);
    const std::vector<std::string> failures =
        plausibility.plausible() ? std::vector<std::string>{}
                                 : newFailures(plausibility, *startPlausibility);
    if (failures.empty()) {
      judged = std::move(plausibility);
      return result;
    }
    // Where the targets conflict, the paper's weighting of E_m outweighs E_s at every weight:
    // in the designer's latency run the same fin, to three digits, came out at 0.1, 0.5 and 0.9.
    // When a stronger weight breaks the body exactly as the weaker one did (the same failures,
    // to the digits shown), the next would too, and each attempt costs a full stage 2.
    const bool asBefore = joined(failures) == broke;
    broke = joined(failures);
    char weight[32];
    std::snprintf(weight, sizeof weight, "lambda %g: ", lambda);
    report.retriedBecause += (report.retriedBecause.empty() ? "" : "; ") + (weight + broke);
    if (asBefore) break;
  }
  report.rejected = true;
  report.rejectedBecause = "every smoothness weight tried made the body implausible: " + broke;
  judged = startPlausibility;
  return start;
}

Predictor::Impl::State Predictor::Impl::vertexStageWith(const Call& call, const State& start,
                                                        double lambda, StageReport& report) const {
  const PredictionParameters& parameters = call.parameters;
  const SmoothnessSolver* solver =
      parameters.stage2Solver == Stage2Solver::GaussNewton ? &smoothnessSolver() : nullptr;
  const Vertices& reference = *start.shape;
  Vertices x = reference;
  std::optional<MeasurementEnergy> energy =
      call.energyOf(start.measured.linearisations, x, EnergyWeighting::Paper);
  // Stage 2 weighs segments as the paper does, where a mass taken as one segment of its cube
  // side (about 430 mm) outweighs a girth by 10^5 per mm: a weight that disagreed with the
  // girths (ANSUR men row 3217, every measurement given) was met by pulling a girth 46 mm off.
  // Instead a 1 % weight error costs what a 10 mm girth error does, the limits of a broken body
  // (bench --suite real):
  // a girth of ~100 hull segments costs ~4 per mm^2, so the cube side's ~1.4 mm per 1 % gets a
  // stiffness of sqrt(4 (10 / 1.4)^2) ~ 14 on its per-measurement residual.
  const std::optional<MassEnergy> mass =
      call.massEnergy(EnergyWeighting::PerMeasurement, kStage2MassStiffness);
  for (int r = 0; r < parameters.s && energy; ++r) {
    call.cancel.throwIfCancelled();
    const VertexFit stage(topology, smoothness, solver, *energy, reference, lambda,
                          mass ? &*mass : nullptr);
    const auto observer = [&](int iteration, const Eigen::VectorXd& at, double e) {
      call.cancel.throwIfCancelled();
      if (!call.progress) return;
      auto v = std::make_shared<Vertices>(at.size() / 3, 3);
      asShapeVector(*v) = at;
      call.report(Stage::Stage2, r, iteration, e, std::move(v), false);
    };
    TerminationCriteria stop = call.criteria;
    stop.negligibleEnergy =
        (1.0 - lambda) * (energy->negligibleValue(parameters.relativeEnergyTolerance) +
                          (mass ? mass->negligibleValue(parameters.relativeEnergyTolerance) : 0.0));
    const Vertices before = x;
    const MinimiserReport done = solver ? stage.minimiseGaussNewton(x, stop, observer, call.cancel)
                                        : stage.minimiseLbfgs(x, stop, observer);
    report.iterations += done.iterations;
    report.finalEnergy = done.energy;
    // A girth left its loop there (a conflicting weight, say, pulled volume out of a limb into
    // the slice): go back towards the last sound shape, to the furthest point where every given
    // girth is a loop again, as stage 1 does. Going all the way back threw away the whole
    // stage, leaving a heavy woman's girths 40 mm off.
    energy = call.relinearise(x, EnergyWeighting::Paper);
    for (double t = 0.5; !energy && t > 0.1; t *= 0.5) {
      Vertices between = before + t * (x - before);
      energy = call.relinearise(between, EnergyWeighting::Paper);
      if (energy) x = std::move(between);
    }
    if (!energy) x = before;
  }
  State result{start.z, std::make_shared<const Vertices>(std::move(x)), {}};
  result.measured = call.measure(*result.shape);
  return keep(result.measured, start.measured, report) ? result : start;
}

Predictor::Impl::State Predictor::Impl::stage1(const Call& call,
                                                const State& featureAnalysisState,
                                                PredictionResult& result) const {
  const StageClock clock;
  // Each measurement by its error in mm (EnergyWeighting::PerMeasurement): with the paper's
  // weights stature outweighs a girth by 10^8, and from a feature-analysis start whose girths
  // were 2 mm off stage 1 met the lengths to a micrometre and left the girths 10-40 mm off.
  State state = guardedShapeSpaceStage(call, featureAnalysisState, result.stage1,
                                       EnergyWeighting::PerMeasurement);
  clock.stop(result.stage1);
  result.stage1.misfit = state.measured.misfit;
  recordOutcomes(state.measured, &MeasurementOutcome::afterStage1, result);
  call.report(Stage::Stage1, call.parameters.s - 1, result.stage1.iterations,
              result.stage1.finalEnergy, state.shape, true);
  return state;
}

Predictor::Impl::State Predictor::Impl::stage2(const Call& call, State state,
                                                const State& featureAnalysisState,
                                                PredictionResult& result,
                                                std::optional<Plausibility>& judged) const {
  const StageClock clock;
  const State stage1State = state;
  state = vertexStage(call, state, result.stage2, judged);
  // Only where the first weight broke the body: elsewhere the retries would cost the designer
  // a stage 2 or two for nothing.
  const bool struggled = result.stage2.rejected || !result.stage2.retriedBecause.empty();
  std::optional<State> scaledStage1;
  if (struggled) retryWithGirthsScaled(call, stage1State, state, result, judged, scaledStage1);
  const auto stillMissing = [&] {
    return result.stage2.rejected || (struggled && call.misses(state.measured));
  };
  if (stillMissing()) retryFromPaperStage1(call, featureAnalysisState, state, result, judged);
  if (stillMissing() && call.weightGiven())
    retryWithoutWeight(call, featureAnalysisState, state, result, judged);
  // Where every retry broke the body, stage 1's body with its girths scaled beats stage 1's
  // own if it fits the targets better (a heavy man's hip 92 mm short on a small model).
  if (result.stage2.rejected && scaledStage1 && better(*scaledStage1, {}, state, judged)) {
    result.stage2.rejected = false;
    result.stage2.retriedBecause = result.stage2.rejectedBecause +
                                   "; every retry broke the body too, and stage 1's shape with "
                                   "its girths' parts scaled stands";
    result.stage2.rejectedBecause.clear();
    state = std::move(*scaledStage1);
    judged = assess(state);
  }
  clock.stop(result.stage2);
  result.stage2.misfit = state.measured.misfit;
  recordOutcomes(state.measured, &MeasurementOutcome::achieved, result);
  call.report(Stage::Stage2, call.parameters.s - 1, result.stage2.iterations,
              result.stage2.finalEnergy, state.shape, true);
  return state;
}

std::optional<Predictor::Impl::State>
Predictor::Impl::girthScaledStage2(const Call& call, const State& start, StageReport& report,
                                   std::optional<Plausibility>& judged) const {
  std::vector<std::pair<int, double>> girths;
  for (std::size_t g = 0; g < call.given.size(); ++g)
    if (call.definition(call.given[g]).kind() == MeasurementKind::Circumference)
      girths.emplace_back(call.given[g], call.givenValues[g]);
  if (girths.empty() || !judge) return std::nullopt;
  State scaled{start.z, nullptr, {}};
  scaled.shape = std::make_shared<const Vertices>(scaleGirths(
      *start.shape, model->faces, model->measurementSet, measurer, topology, girths));
  scaled.measured = call.measure(*scaled.shape);
  if (!scaled.measured.sound() || !newFailures(assess(scaled), assess(start)).empty())
    return std::nullopt;
  State out = vertexStage(call, scaled, report, judged);
  report.retriedBecause = "the girths' parts scaled about their slices first" +
                          (report.retriedBecause.empty() ? "" : "; " + report.retriedBecause);
  return out; // when rejected, the scaled body itself
}

// Stage 2 meets a girth through its hull's corners, which lie on one line around the body: a
// hip 40-60 mm short after stage 1 (ANSUR men on a small model) came out as a ridge along that
// line at lambda 0.1 and 0.5, and 20 mm short at 0.9. From a body whose girths' parts were
// widened about their slices first, stage 2 has a few mm left to meet.
void Predictor::Impl::retryWithGirthsScaled(const Call& call, const State& stage1State,
                                            State& state, PredictionResult& result,
                                            std::optional<Plausibility>& judged,
                                            std::optional<State>& lastResort) const {
  StageReport again;
  std::optional<Plausibility> judgedAgain;
  std::optional<State> other = girthScaledStage2(call, stage1State, again, judgedAgain);
  if (!other) return;
  if (again.rejected) {
    lastResort = std::move(*other);
    return;
  }
  if (!better(*other, judgedAgain, state, judged)) return;
  again.iterations += result.stage2.iterations;
  again.retriedBecause = "from stage 1's shape: " +
                         (result.stage2.rejected ? result.stage2.rejectedBecause
                                                 : result.stage2.retriedBecause) +
                         "; started again with " + again.retriedBecause;
  result.stage2 = again;
  state = std::move(*other);
  judged = std::move(judgedAgain);
}

// Stage 2 meets a girth by moving a band of vertices, a straight length only by moving its two
// ends. Where stage 1's balance left lengths a few mm off and every stage-2 weight pulled a fin,
// stage 2 starts again from the paper's stage 1, which meets lengths first.
void Predictor::Impl::retryFromPaperStage1(const Call& call, const State& featureAnalysisState,
                                           State& state, PredictionResult& result,
                                           std::optional<Plausibility>& judged) const {
  StageReport paperStage1, again;
  std::optional<Plausibility> judgedAgain;
  const State start =
      guardedShapeSpaceStage(call, featureAnalysisState, paperStage1, EnergyWeighting::Paper);
  std::optional<State> scaled = girthScaledStage2(call, start, again, judgedAgain);
  State other = scaled ? std::move(*scaled) : vertexStage(call, start, again, judgedAgain);
  if (again.rejected || !better(other, judgedAgain, state, judged)) return;
  again.iterations += result.stage2.iterations;
  again.retriedBecause = "from stage 1's shape: " +
                         (result.stage2.rejected ? result.stage2.rejectedBecause
                                                 : result.stage2.retriedBecause +
                                                       "; a target was still missed") +
                         "; started again from the paper's stage 1" +
                         (again.retriedBecause.empty() ? "" : "; " + again.retriedBecause);
  result.stage2 = again;
  result.stage1.iterations += paperStage1.iterations;
  result.stage1.misfit = start.measured.misfit;
  result.stage1.rejected = paperStage1.rejected;
  result.stage1.rejectedBecause = paperStage1.rejectedBecause;
  result.stage1Vertices = *start.shape;
  recordOutcomes(start.measured, &MeasurementOutcome::afterStage1, result);
  state = std::move(other);
  judged = std::move(judgedAgain);
}

// The weight may be what the lengths and girths cannot meet together on this population (ANSUR
// men row 1827, every measurement given through a small model: buttock 61 mm off with the
// weight, within 5 mm without). Both stages run again without it, and that body is kept if it
// fits all the targets, the weight counted as its cube side, better: the weight yields, and the
// report shows by how much.
void Predictor::Impl::retryWithoutWeight(const Call& call, const State& featureAnalysisState,
                                         State& state, PredictionResult& result,
                                         std::optional<Plausibility>& judged) const {
  Call relaxed = call;
  for (std::size_t g = 0; g < relaxed.given.size(); ++g)
    if (relaxed.definition(relaxed.given[g]).isMass()) {
      relaxed.given.erase(relaxed.given.begin() + std::ptrdiff_t(g));
      relaxed.givenValues.erase(relaxed.givenValues.begin() + std::ptrdiff_t(g));
      break;
    }
  if (!relaxed.fitting()) return;
  StageReport relaxedStage1, relaxedStage2;
  std::optional<Plausibility> judgedRelaxed;
  const State start = guardedShapeSpaceStage(relaxed, featureAnalysisState, relaxedStage1,
                                              EnergyWeighting::PerMeasurement);
  State other = vertexStage(relaxed, start, relaxedStage2, judgedRelaxed);
  other.measured = call.measure(*other.shape); // the misfit with the weight counted
  if (relaxedStage2.rejected || !better(other, judgedRelaxed, state, judged)) return;
  relaxedStage2.iterations += result.stage2.iterations;
  relaxedStage2.retriedBecause = "with the weight: " +
                                 (result.stage2.rejected ? result.stage2.rejectedBecause
                                                         : "a target was still missed") +
                                 "; the lengths and girths fitted without the weight, which yields";
  result.stage2 = relaxedStage2;
  result.stage1.iterations += relaxedStage1.iterations;
  result.stage1Vertices = *start.shape;
  recordOutcomes(call.measure(*start.shape), &MeasurementOutcome::afterStage1, result);
  state = std::move(other);
  judged = std::move(judgedRelaxed);
}

Call Predictor::Impl::begin(const Targets& targets, const PredictionParameters& parameters,
                            const ProgressCallback& progress, const CancellationToken& cancel,
                            PredictionResult& result) const {
  const Model& m = *model;
  const int count = m.measurementCount();
  if (static_cast<int>(targets.size()) != count)
    throw std::invalid_argument("predict: " + std::to_string(targets.size()) +
                                " targets given, the model has " + std::to_string(count) +
                                " measurements");
  checkParameters(parameters);
  for (std::size_t i = 0; i < targets.size(); ++i)
    if (const auto& t = targets[i]; t && (!std::isfinite(*t) || *t <= 0.0))
      throw std::invalid_argument("predict: the target of '" + m.measurementSet.measurements[i].name +
                                  "' must be a positive number");
  Targets fitted = targets;
  result.adjustedTargets = fitTargetsToTriangles(m, triangles, fitted);
  Call call{m, measurer, parameters, progress, cancel, {}, {}, {}};
  for (int i = 0; i < count; ++i)
    if (const auto& t = fitted[std::size_t(i)]) {
      call.given.push_back(i);
      call.givenValues.push_back(*t);
    }
  call.criteria = {parameters.maxIterations, parameters.gradientTolerance,
                   parameters.relativeEnergyTolerance};
  call.criteria.lengthTolerance = parameters.lengthTolerance;
  call.criteria.misfitShare = parameters.misfitShare;

  result.method = parameters.method;
  result.measurements.resize(std::size_t(count));
  return call;
}

Vertices Predictor::Impl::featureAnalysisOnly(const Targets& targets,
                                              const PredictionParameters& parameters) const {
  PredictionResult result;
  const ProgressCallback none;
  const CancellationToken never;
  return *featureAnalysis(begin(targets, parameters, none, never, result), result).shape;
}

PredictionResult Predictor::Impl::predict(const Targets& targets,
                                          const PredictionParameters& parameters,
                                          const ProgressCallback& progress,
                                          const CancellationToken& cancel) const {
  const Model& m = *model;
  PredictionResult result;
  const Call call = begin(targets, parameters, progress, cancel, result);
  cancel.throwIfCancelled();
  StageClock clock;
  State state = featureAnalysis(call, result);
  clock.stop(result.featureAnalysis);
  result.featureAnalysis.misfit = state.measured.misfit;
  result.featureAnalysisVertices = *state.shape;
  recordOutcomes(state.measured, &MeasurementOutcome::afterFeatureAnalysis, result);
  recordOutcomes(state.measured, &MeasurementOutcome::afterStage1, result);
  call.report(Stage::FeatureAnalysis, 0, 0, 0.0, state.shape, true);

  // After the report above, so that the designer draws feature analysis's shape at once; its
  // time counts as stage 1's.
  StageReport unfolding;
  if (parameters.method != Method::FeatureAnalysis && call.fitting() && judge &&
      parameters.stage2Guard) {
    const StageClock unfoldClock;
    unfoldFeatureAnalysis(call, state);
    unfoldClock.stop(unfolding);
  }
  const State featureAnalysisState = state;
  if (parameters.method != Method::FeatureAnalysis && call.fitting()) {
    state = stage1(call, featureAnalysisState, result);
    result.stage1.milliseconds += unfolding.milliseconds;
    result.stage1.cpuMilliseconds += unfolding.cpuMilliseconds;
  }
  result.stage1Vertices = *state.shape;

  std::optional<Plausibility> judged; // the final shape's, if stage 2 judged it already
  if (parameters.method == Method::Full && call.fitting())
    state = stage2(call, std::move(state), featureAnalysisState, result, judged);
  // Errors are against what was asked, not against the targets moved to close a triangle.
  for (const TargetAdjustment& a : result.adjustedTargets)
    result.measurements[std::size_t(a.measurement)].target = a.given;
  result.vertices = *state.shape;
  result.plausibility = judged ? std::move(*judged) : assess(state);
  result.linearisations = std::move(state.measured.linearisations);
  // Shapes of the shape space are their own projection (up to the basis' float rounding).
  result.mahalanobis = parameters.method == Method::Full && call.fitting()
                           ? normalisedOfShape(m.shapeSpace, scaled, result.vertices).norm()
                           : state.z.norm();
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

Vertices Predictor::featureAnalysis(const Targets& targets,
                                    const PredictionParameters& parameters) const {
  return impl_->featureAnalysisOnly(targets, parameters);
}

PredictionResult predictOnce(std::shared_ptr<const Model> model, const Targets& targets,
                             const PredictionParameters& parameters) {
  const bool gaussNewton =
      parameters.method == Method::Full && parameters.stage2Solver == Stage2Solver::GaussNewton;
  return Predictor(std::move(model), gaussNewton).predict(targets, parameters);
}

} // namespace mensura
