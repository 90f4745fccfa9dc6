#pragma once
// The population the designer opens with no arguments: generated in memory by Mensura's own
// code (no download), then trained and cached like any other set.

#include "core/common/Cancellation.h"
#include "core/io/TrainingSetFile.h"
#include "core/population/TrainingSet.h"

#include <QString>

namespace mensura::ui {

// Generates the built-in training set. progress: subjects done of total.
TrainingSet builtInPopulation(const LoadProgress& progress, const CancellationToken& cancel);

// Changes whenever the generated population would (generator parameters), for the model cache.
QString builtInPopulationKey();

} // namespace mensura::ui
