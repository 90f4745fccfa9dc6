#include "ui/BuiltInPopulation.h"

#include "core/population/BuiltInPopulation.h"

#include <QObject>

namespace mensura::ui {

TrainingSet builtInPopulation(synth::SexMix sex, const LoadProgress& progress,
                              const CancellationToken& cancel) {
  synth::SyntheticOptions options = builtInPopulationOptions(sex);
  options.progress = progress;
  options.cancel = cancel;
  TrainingSet set = synth::generateSyntheticPopulation(options);
  set.name = builtInPopulationName(sex); // as mensura-cli's, which shares the cached model
  return set;
}

QString describe(synth::SexMix sex) {
  switch (sex) {
  case synth::SexMix::Female:
    return QObject::tr("women");
  case synth::SexMix::Male:
    return QObject::tr("men");
  case synth::SexMix::Mixed:
    return QObject::tr("women and men");
  }
  return {};
}

QString toSettingsString(synth::SexMix sex) {
  return QString::fromLatin1(toString(sex));
}

std::optional<synth::SexMix> sexMixFromString(const QString& text) {
  return mensura::sexMixFromString(text.toStdString());
}

} // namespace mensura::ui
