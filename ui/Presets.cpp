#include "ui/Presets.h"

#include "ui/DesignSession.h"

namespace mensura::ui {

QString Preset::name() const {
  // 5th, 50th and 95th (and any other whole percentile but the 1st, 2nd, 3rd, 21st, ...).
  const int last = percentile % 10, tens = percentile % 100 / 10;
  const char* suffix = tens == 1 || last > 3 || last == 0 ? "th" : last == 1 ? "st" : last == 2 ? "nd" : "rd";
  const QString ordinal = QString::number(percentile) + suffix;
  return sex == AnsurGroup::Male ? QObject::tr("%1 percentile man").arg(ordinal)
                                 : QObject::tr("%1 percentile woman").arg(ordinal);
}

double Preset::statureMm() const {
  return *ansurQuantile(sex, "stature", percentile);
}

std::vector<Preset> standardPresets() {
  std::vector<Preset> presets;
  for (const AnsurGroup sex : {AnsurGroup::Female, AnsurGroup::Male})
    for (const int p : {5, 50, 95}) presets.push_back({sex, p});
  return presets;
}

bool applyPreset(DesignSession& session, const Preset& preset) {
  if (!session.hasModel()) return false;
  const int stature = session.model().measurementSet.indexOf("stature");
  if (stature < 0) return false;
  session.undoStack()->beginMacro(QObject::tr("Preset: %1").arg(preset.name()));
  session.resetAll();
  session.setTarget(stature, preset.statureMm());
  session.undoStack()->endMacro();
  return true;
}

} // namespace mensura::ui
