#include "ui/BuiltInPopulation.h"

#include <QObject>

namespace mensura::ui {

namespace {

// The built-in set: 200 bodies of the chosen sex (women and men alternating for Mixed) at
// medium resolution (24k vertices), seed 1. Large enough for many PCA modes, small enough to
// generate and train within a couple of minutes on two cores the first time (the model is
// cached after that).
synth::SyntheticOptions builtInOptions(synth::SexMix sex) {
  synth::SyntheticOptions options;
  options.subjects = 200;
  options.seed = 1;
  options.sex = sex;
  options.resolution = synth::Resolution::Medium;
  return options;
}

} // namespace

TrainingSet builtInPopulation(synth::SexMix sex, const LoadProgress& progress,
                              const CancellationToken& cancel) {
  synth::SyntheticOptions options = builtInOptions(sex);
  options.progress = progress;
  options.cancel = cancel;
  return synth::generateSyntheticPopulation(options);
}

QString builtInPopulationKey(synth::SexMix sex) {
  const synth::SyntheticOptions o = builtInOptions(sex);
  return QStringLiteral("%1|subjects=%2|seed=%3|sex=%4|resolution=%5")
      .arg(QString::fromLatin1(synth::syntheticGeneratorVersion()))
      .arg(o.subjects)
      .arg(qulonglong(o.seed))
      .arg(int(o.sex))
      .arg(QString::fromLatin1(synth::toString(o.resolution)));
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
  switch (sex) {
  case synth::SexMix::Female:
    return "female";
  case synth::SexMix::Male:
    return "male";
  case synth::SexMix::Mixed:
    return "mixed";
  }
  return "mixed";
}

std::optional<synth::SexMix> sexMixFromString(const QString& text) {
  for (const synth::SexMix s : {synth::SexMix::Female, synth::SexMix::Male, synth::SexMix::Mixed})
    if (text == toSettingsString(s)) return s;
  return std::nullopt;
}

} // namespace mensura::ui
