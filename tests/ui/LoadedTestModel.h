#pragma once
// The GUI tests' model: the analytic test population (TestPopulation.h), trained once and
// prepared for predicting (predictor and measurer).

#include "TestPopulation.h"
#include "ui/DesignSession.h"

namespace mensura::test {

inline const ui::LoadedModel& loadedTestModel() {
  static const ui::LoadedModel m = ui::prepareModel(testModel(), "test population");
  return m;
}

} // namespace mensura::test
