#pragma once
// What `mensura-cli train` does: measure every training subject, build the PCA shape space,
// fit feature analysis from the measurements to the normalised PCA weights (paper §3.2), and
// keep the measurement statistics and the roughest training mesh for the evaluation.

#include "core/common/Cancellation.h"
#include "core/model/Model.h"
#include "core/model/TrainingSet.h"

#include <functional>
#include <string>

namespace mensura {

struct TrainingOptions {
  double varianceShare = 1.0; // (0, 1]: PCA components kept, see principalComponents()
  int threads = 0;            // for measuring the subjects; 0 = one per core
};

// Called on the calling thread: the step ("measuring", "pca", "feature analysis") and how far
// it is (done of total; total 1 for steps that report only their end).
using TrainingProgress = std::function<void(const std::string& step, int done, int total)>;

// set:      in, at least two subjects of the template's topology, at least one measurement
// options:  in, see above
// progress: in, optional; cancel: in, polled between subjects and PCA blocks
// Throws InputError (source: the set's manifest, or its name if generated) for a set that
// cannot make a model: fewer than two
// subjects, a subject with another vertex count or non-finite coordinates, no measurements, a
// measurement that is not finite and positive on some subject (naming both); Cancelled.
Model trainModel(const TrainingSet& set, const TrainingOptions& options = {},
                 const TrainingProgress& progress = {}, const CancellationToken& cancel = {});

} // namespace mensura
