// TargetValues that cannot be one person's (core/model/TargetContradictions): a pair reversing an
// order that every training body keeps by at least kOrderRatio is found, with the training
// ratio; orders that training bodies keep only narrowly (waist under chest) are not judged.
#include "core/model/TargetContradictions.h"

#include <QtTest>

using namespace mensura;

namespace {

// Five training bodies: stature, crotch height (0.45 to 0.48 of it), chest, waist (0.8 to
// 1.05 of the chest).
Model population() {
  Model model;
  for (const char* name : {"stature", "crotch_height", "chest_circumference", "waist_circumference"}) {
    MeasurementDefinition m;
    m.name = name;
    if (model.measurementSet.measurements.size() < 2)
      m.shape = HeightDefinition{};
    else
      m.shape = CircumferenceDefinition{};
    model.measurementSet.measurements.push_back(m);
  }
  model.trainingMeasurements.resize(5, 4);
  model.trainingMeasurements << 1700, 800, 1000, 800, //
      1600, 740, 950, 900,                           //
      1800, 830, 1100, 1000,                         //
      1550, 720, 900, 945,                           //
      1750, 790, 1050, 1100;
  return model;
}

} // namespace

class TargetContradictionsTest : public QObject {
  Q_OBJECT
private slots:
  void findsACrotchAboveTheStature() {
    const Model model = population();
    const TargetValues targets{1500.0, 1400.0, std::nullopt, std::nullopt};
    const std::vector<TargetContradiction> found = findTargetContradictions(model, targets);
    QCOMPARE(found.size(), std::size_t{1});
    QCOMPARE(found[0].smaller, 1);
    QCOMPARE(found[0].larger, 0);
    QCOMPARE(found[0].smallestTrainingRatio, 1700.0 / 800.0); // the least ratio in training
    QCOMPARE(found[0].givenRatio, 1500.0 / 1400.0);
    const QString text = QString::fromStdString(found[0].describe(model, targets));
    QVERIFY2(text.contains("stature 1500.0 mm is 1.07 times crotch_height 1400.0 mm, but in "
                           "every training body it is at least 2.12 times"),
             qPrintable(text));
    // Reversed, too.
    QCOMPARE(findTargetContradictions(model, {1400.0, 1500.0, std::nullopt, std::nullopt}).size(),
             std::size_t{1});
  }

  void acceptsWhatOnePersonCanHave() {
    const Model model = population();
    // A waist above the chest: two training bodies have it, so it is no contradiction.
    QVERIFY(findTargetContradictions(model, {1700.0, 790.0, 1000.0, 1200.0}).empty());
    // A crotch at 0.75 of the stature is unusual but leaves part of the gap (1.33 > 1.28).
    QVERIFY(findTargetContradictions(model, {1700.0, 1275.0, std::nullopt, std::nullopt}).empty());
    // A chest as large as the stature: two families, not compared.
    QVERIFY(findTargetContradictions(model, {1500.0, std::nullopt, 1500.0, std::nullopt}).empty());
    // Unset targets are never judged, and a model without training measurements judges nothing.
    QVERIFY(findTargetContradictions(model, {std::nullopt, 1400.0, std::nullopt, std::nullopt}).empty());
    QVERIFY(findTargetContradictions(Model{}, {1500.0, 1400.0}).empty());
  }
};

QTEST_APPLESS_MAIN(TargetContradictionsTest)
#include "TargetContradictionsTest.moc"
