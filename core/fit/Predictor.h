#pragma once
// The stateful solver a slider-driven GUI needs: made once per model, it precomputes what every
// prediction reuses (the rows of A that measurements touch, the edge graph, the factorised
// smoothness system) and then answers many predict() calls cheaply. predict() is const and
// thread-safe; several threads may share one Predictor. predictOnce() is the one-off form.

#include "core/common/Cancellation.h"
#include "core/fit/Prediction.h"
#include "core/model/Model.h"

#include <memory>

namespace mensura {

class Predictor {
public:
  // prepareStage2: factorise the stage-2 smoothness system now (about 0.4 s at 60k triangles)
  // rather than on the first Gauss-Newton prediction. Throws std::invalid_argument for a null
  // model or measurement definitions that do not fit its topology.
  explicit Predictor(std::shared_ptr<const Model> model, bool prepareStage2 = true);
  ~Predictor();
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;

  const Model& model() const;

  // targets:  in, one entry per model measurement (nullopt = infer it)
  // progress: in, called on the calling thread after each stage and iteration
  // cancel:   in, polled at least once per iteration; throws Cancelled when set
  // Throws std::invalid_argument for a wrong targets size, a NaN or non-positive target, or a
  // parameter outside its range (PredictionParameterTable.h).
  PredictionResult predict(const Targets& targets, const PredictionParameters& parameters = {},
                           const ProgressCallback& progress = {},
                           const CancellationToken& cancel = {}) const;

  // The body of feature analysis alone: the first shape predict() reports, in about a
  // millisecond, without predict()'s plausibility report. A designer shows it at once while
  // predict() refines it on another thread. Throws as predict() does.
  Vertices featureAnalysis(const Targets& targets,
                           const PredictionParameters& parameters = {}) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

PredictionResult predictOnce(std::shared_ptr<const Model> model, const Targets& targets,
                             const PredictionParameters& parameters = {});

} // namespace mensura
