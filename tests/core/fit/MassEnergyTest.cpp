#include "core/fit/MassEnergy.h"

#include "FitTestSupport.h"
#include "core/measure/EnclosedVolume.h"

#include <cmath>

#include <QtTest>

using namespace mensura;

class MassEnergyTest : public QObject {
  Q_OBJECT
private slots:
  // A 100 mm box of density 1000 kg/m^3 weighs 1 kg; the cube's side is the length it stands for.
  void aBoxWeighsItsVolumeTimesItsDensity() {
    const TriangleMesh b = box({100, 100, 100}, 3);
    const MassEnergy paper(b.faces, MassDefinition{1000.0}, 1.0, EnergyWeighting::Paper);
    QVERIFY(std::abs(paper.massOf(b.vertices) - 1.0) < 1e-12);
    QVERIFY(std::abs(paper.residual(b.vertices)) < 1e-9); // the target is met
    MeasurementDefinition weight;
    weight.shape = MassDefinition{1000.0};
    QVERIFY(std::abs(lengthEquivalent(weight, 8.0) - 200.0) < 1e-9); // the misfits' length
    QCOMPARE(lengthEquivalent(MeasurementDefinition{}, 8.0), 8.0);
    // 8 kg is a 200 mm cube: r = c^2 - c_t^2 = 100^2 - 200^2, or that over 2 c_t.
    const MassEnergy heavier(b.faces, MassDefinition{1000.0}, 8.0, EnergyWeighting::Paper);
    QVERIFY(std::abs(heavier.residual(b.vertices) - (1e4 - 4e4)) < 1e-6);
    const MassEnergy perMeasurement(b.faces, MassDefinition{1000.0}, 8.0,
                                    EnergyWeighting::PerMeasurement);
    QVERIFY(std::abs(perMeasurement.residual(b.vertices) - (1e4 - 4e4) / 400.0) < 1e-9);
    QVERIFY(std::abs(perMeasurement.value(b.vertices) - 75.0 * 75.0) < 1e-6);
    // A stiffness multiplies the residual (stage 2 weighs a weight as a girth, Predictor.cpp).
    const MassEnergy stiff(b.faces, MassDefinition{1000.0}, 8.0, EnergyWeighting::PerMeasurement, 14.0);
    QVERIFY(std::abs(stiff.residual(b.vertices) - 14.0 * perMeasurement.residual(b.vertices)) < 1e-9);
    // Negligible: c off c_t by 1e-6 of it, (2 eps c_t^2 scale)^2.
    QVERIFY(std::abs(perMeasurement.negligibleValue(1e-6) - std::pow(2e-6 * 4e4 / 400, 2)) < 1e-18);
  }

  void gradientAgreesWithFiniteDifferences() {
    const test::MeasuredToy toy = test::measuredToy(1000);
    const double kg = 1e-6 * enclosedVolume(toy.mesh.faces, toy.mesh.vertices);
    for (const EnergyWeighting w : {EnergyWeighting::Paper, EnergyWeighting::PerMeasurement}) {
      const MassEnergy energy(toy.mesh.faces, MassDefinition{1000.0}, 1.03 * kg, w);
      Vertices analytic;
      const double e = energy.value(toy.mesh.vertices, analytic);
      QVERIFY(e > 0.0);
      QCOMPARE(e, energy.value(toy.mesh.vertices));
      const Vertices numeric = test::numericGradient(
          [&](const Vertices& v) { return energy.value(v); }, toy.mesh.vertices, 1e-3);
      QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-6,
               qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
    }
  }

  void refusesANonPositiveTarget() {
    const TriangleMesh b = box({10, 10, 10}, 1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MassEnergy(b.faces, MassDefinition{1000.0}, 0.0, EnergyWeighting::Paper));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MassEnergy(b.faces, MassDefinition{-1.0}, 1.0, EnergyWeighting::Paper));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MassEnergy(b.faces, MassDefinition{1000.0}, 1.0, EnergyWeighting::Paper, 0.0));
  }
};

QTEST_APPLESS_MAIN(MassEnergyTest)
#include "MassEnergyTest.moc"
