#pragma once
// Percentile people: the 5th, 50th and 95th percentile woman and man of ANSUR II, set by their
// stature (the sex's ANSUR II percentile) with every other measurement inferred by the model,
// as ergonomics practice names its reference bodies.

#include "core/population/AnsurPercentiles.h"

#include <QString>

#include <vector>

namespace mensura::ui {

class DesignSession;

struct Preset {
  AnsurGroup sex = AnsurGroup::Female; // Female or Male
  int percentile = 50;
  QString name() const;   // "95th percentile man"
  double statureMm() const; // the sex's ANSUR II stature at that percentile
};

// 5th, 50th, 95th woman, then the same for men.
std::vector<Preset> standardPresets();

// Unpins everything and sets the stature, as one undo step named after the preset. The
// session's model should be of the preset's sex (the window switches the built-in population
// first). Returns false (and changes nothing) when the model has no stature.
bool applyPreset(DesignSession& session, const Preset& preset);

} // namespace mensura::ui
