#pragma once
// The population the designer opens with no arguments: generated in memory by Mensura's own
// code (no download), then trained and cached like any other set. Women, men, or both (the
// designer's population control); each is its own model with its own cache file.

#include "core/common/Cancellation.h"
#include "core/io/TrainingSetFile.h"
#include "core/model/TrainingSet.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <QString>

namespace mensura::ui {

// Generates the built-in training set of that sex. progress: subjects done of total.
TrainingSet builtInPopulation(synth::SexMix sex, const LoadProgress& progress,
                              const CancellationToken& cancel);

// "women", "men", "women and men": for titles and menus.
QString describe(synth::SexMix sex);
// "female", "male", "mixed" (settings, the command line) and back.
QString toSettingsString(synth::SexMix sex);
std::optional<synth::SexMix> sexMixFromString(const QString& text);

} // namespace mensura::ui
