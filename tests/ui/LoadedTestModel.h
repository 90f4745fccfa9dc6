#pragma once
// The GUI tests' model: the analytic test population (TestPopulation.h), trained once and
// prepared for predicting, and a Measurer of its own to check the bodies with.

#include "TestPopulation.h"
#include "core/measure/Measurer.h"
#include "ui/DesignSession.h"

namespace mensura::test {

inline const ui::LoadedModel& loadedTestModel() {
  static const ui::LoadedModel m = ui::prepareModel(testModel(), "test population");
  return m;
}

inline const Measurer& testMeasurer() {
  static const Measurer m(testModel()->faces, testModel()->measurementSet);
  return m;
}

} // namespace mensura::test
