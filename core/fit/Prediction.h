#pragma once
// The vocabulary of a prediction: what the caller asks for (targets and parameters), what it
// hears while the predictor works (Progress), and what it gets (PredictionResult). The GUI and
// the CLI format the same PredictionResult; neither recomputes it.

#include "core/measure/Linearisation.h"
#include "core/mesh/TriangleMesh.h"
#include "core/model/LandmarkTriangles.h"
#include "core/model/Plausibility.h"

#include <algorithm>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mensura {

enum class Method {
  FeatureAnalysis, // "fa": W = B P, clamped at l (Allen et al.)
  Pca,             // "pca": stage 1 only, minimise E_m over W (paper §4.1)
  Full             // "full": stage 1 then stage 2 over the vertices (paper §4.2)
};

enum class Stage { FeatureAnalysis, Stage1, Stage2 };

enum class Stage2Solver {
  GaussNewton, // sparse normal equations, smoothness part factorised once per model
  Lbfgs        // the paper's reference: L-BFGS over all vertex coordinates
};

struct PredictionParameters {
  Method method = Method::Full;
  double l = 3.0;        // clamp of each normalised PCA weight, in standard deviations
  double lambda = 0.1;   // weight of the smoothness energy in stage 2
  int s = 3;             // relinearisations (geodesic paths, hulls) per stage
  int maxIterations = 100;              // per optimisation (paper §4.3)
  double gradientTolerance = 1e-8;      // stop when |grad| is below (paper §4.3)
  double relativeEnergyTolerance = 1e8 * 2.220446049250313e-16; // 1e8 machine eps (§4.3)
  // Also stop an optimisation once an iteration moves no given measurement's linearised
  // length by more than lengthTolerance (mm) + misfitShare * the largest remaining misfit
  // (both 0: the paper's criteria alone; see TerminationCriteria). 1 um is 50 times finer
  // than the accuracy asked of the lengths (0.05 mm); this ends the linear tails of both
  // stages with 30 measurements, which decided nothing.
  double lengthTolerance = 1e-3;
  double misfitShare = 0.01;
  Stage2Solver stage2Solver = Stage2Solver::GaussNewton;
  // Stage 1 minimises within |z_i| <= l (ShapeSpaceFit::minimise). false: the paper's order,
  // minimise unconstrained and clamp afterwards, which can land far from the minimum and
  // fit worse than feature analysis (kept as the reference).
  bool stage1WithinBounds = true;
  // Stage-1 progress reports carry a freshly reconstructed mesh every this many iterations
  // (each costs one product with the 3m x k basis, ~6 ms at 60k triangles); the reports in
  // between repeat the last mesh, and 0 sends only the start and end shapes. Results do not
  // depend on it. A GUI at 60k triangles might choose 5.
  int stage1MeshInterval = 1;
  // Stage 2 is judged and retried with stronger smoothing when it makes the body implausible
  // (stage2LambdaSchedule), and stage 1 backs off towards feature analysis when it does.
  // false: the paper's stages, kept whatever they do to the body.
  bool stage2Guard = true;
};

// The smoothness weights stage 2 tries in turn: the one asked for, then stronger ones while its
// result fails a plausibility check its start passes. Stronger smoothing keeps the body closer
// to the stage-1 shape, which is in the shape space; 0.9 still leaves the measurements a tenth
// of the energy. (The paper's lambda = 1 for tape measurements would be stage 1 alone.)
inline std::vector<double> stage2LambdaSchedule(double asked) {
  std::vector<double> out{asked};
  for (const double stronger : {0.5, 0.9})
    if (stronger > out.back()) out.push_back(stronger);
  return out;
}

// One entry per measurement of the model, in model order; nullopt = not set, to be inferred.
using Targets = std::vector<std::optional<double>>;

struct Progress {
  Stage stage = Stage::FeatureAnalysis;
  int relinearisation = 0; // 0 .. s-1 within the stage
  int iteration = 0;       // within the current optimisation
  double energy = 0.0;
  std::shared_ptr<const Vertices> vertices; // the current shape
  bool stageFinished = false;               // true on the last report of a stage
};
using ProgressCallback = std::function<void(const Progress&)>;

struct MeasurementOutcome {
  double target = 0.0;  // given, or inferred from the given ones
  bool inferred = false;
  // Inferred ones: the conditional SD of the training measurements given the set ones
  // (InferredMeasurements::sd). A body misses its expectation when |error| exceeds it.
  double inferredSd = 0.0;
  double afterFeatureAnalysis = 0.0;
  double afterStage1 = 0.0; // equals afterFeatureAnalysis for method fa
  double achieved = 0.0;    // at the end
  // The final shape's value is not this measurement (a girth whose slice is not one closed
  // loop of its part); its number must not be trusted.
  MeasurementDefect defect = MeasurementDefect::None;
  double error() const { return achieved - target; }
};

struct StageReport {
  double milliseconds = 0.0;    // wall clock
  double cpuMilliseconds = 0.0; // CPU time of the predicting thread: holds on a busy machine
  int iterations = 0; // summed over the relinearisations
  double finalEnergy = 0.0; // of the last optimisation
  // Sum over the given targets of (achieved - target)^2 at the stage's result, mm^2 (a mass as
  // its lengthEquivalent): each stage
  // must do at least as well as the one before.
  double misfit = 0.0;
  // The stage's own result was not kept: its shape had a girth that was not one closed loop,
  // or it fitted the targets worse than its start, which was kept instead (so the pipeline is
  // never worse than feature analysis alone), or (stages 1 and 2, when guarded) it made the
  // body fail a plausibility check its start passes. For feature analysis: its weights had to
  // be shrunk towards the mean.
  bool rejected = false;
  std::string rejectedBecause; // why, for reports; empty when kept
  double lambda = 0.0; // stage 2: the smoothness weight of its last attempt (stage2LambdaSchedule)
  // Stage 2: what each weaker attempt broke ("lambda 0.1: fins (...)"); stage 1: that it kept
  // only part of its step, and why. Empty if nothing was retried.
  std::string retriedBecause;
};

struct PredictionResult {
  Method method = Method::Full;
  Vertices vertices;                 // the final shape
  Vertices featureAnalysisVertices;  // the shape shown at once
  Vertices stage1Vertices;           // the in-shape-space shape (= fa shape for method fa)
  std::vector<MeasurementOutcome> measurements;
  StageReport featureAnalysis, stage1, stage2;
  double mahalanobis = 0.0; // of the final shape's projection onto the PCA space
  Plausibility plausibility; // of the final shape; no checks for a model without its reference
  // Every measurement linearised on the final shape (model order): the segments the overlays
  // draw and the values reported, so that nobody measures the result again.
  std::vector<Linearisation> linearisations;
  // Given targets no body can meet together (a triangle's side longer than the other two),
  // and what was fitted instead (core/model/LandmarkTriangles). measurements[].target stays
  // the given value, so their errors show the miss.
  std::vector<TargetAdjustment> adjustedTargets;
};

} // namespace mensura
