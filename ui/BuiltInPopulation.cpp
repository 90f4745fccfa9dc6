#include "ui/BuiltInPopulation.h"

#include <stdexcept>

namespace mensura::ui {

// Until the in-memory generator of core/population lands, the designer opens sets and models
// given on the command line or with File > Open.
TrainingSet builtInPopulation(const LoadProgress&, const CancellationToken&) {
  throw std::runtime_error("the built-in population is not available in this build: open a "
                           "training set (File > Open training set) or a model");
}

QString builtInPopulationKey() {
  return QStringLiteral("unavailable");
}

} // namespace mensura::ui
