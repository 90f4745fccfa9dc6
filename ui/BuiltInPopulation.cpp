#include "ui/BuiltInPopulation.h"

#include "core/population/synthetic/SyntheticPopulation.h"

namespace mensura::ui {

namespace {

// The built-in set: 100 women and 100 men at medium resolution (24k vertices), seed 1. Large
// enough for many PCA modes, small enough to generate and train within a couple of minutes on
// two cores the first time (the model is cached after that).
synth::SyntheticOptions builtInOptions() {
  synth::SyntheticOptions options;
  options.subjects = 200;
  options.seed = 1;
  options.sex = synth::SexMix::Mixed;
  options.resolution = synth::Resolution::Medium;
  return options;
}

} // namespace

TrainingSet builtInPopulation(const LoadProgress& progress, const CancellationToken& cancel) {
  synth::SyntheticOptions options = builtInOptions();
  options.progress = progress;
  options.cancel = cancel;
  return synth::generateSyntheticPopulation(options);
}

QString builtInPopulationKey() {
  const synth::SyntheticOptions o = builtInOptions();
  return QStringLiteral("%1|subjects=%2|seed=%3|sex=%4|resolution=%5")
      .arg(QString::fromLatin1(synth::syntheticGeneratorVersion()))
      .arg(o.subjects)
      .arg(qulonglong(o.seed))
      .arg(int(o.sex))
      .arg(QString::fromLatin1(synth::toString(o.resolution)));
}

} // namespace mensura::ui
