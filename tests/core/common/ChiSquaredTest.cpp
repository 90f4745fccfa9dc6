// The chi-squared distribution against closed forms and published table values.
#include "core/common/ChiSquared.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

class ChiSquaredTest : public QObject {
  Q_OBJECT
private slots:
  void closedForms() {
    for (const double x : {0.01, 0.5, 1.0, 2.0, 7.5, 30.0}) {
      // k = 2: an exponential; k = 1: the square of a standard normal.
      QVERIFY(std::abs(chiSquaredCdf(x, 2) - (1 - std::exp(-x / 2))) < 1e-14);
      QVERIFY(std::abs(chiSquaredCdf(x, 1) - std::erf(std::sqrt(x / 2))) < 1e-14);
      // k = 4: 1 - e^{-x/2} (1 + x/2).
      QVERIFY(std::abs(chiSquaredCdf(x, 4) - (1 - std::exp(-x / 2) * (1 + x / 2))) < 1e-14);
    }
    QCOMPARE(chiSquaredCdf(0.0, 3), 0.0);
    QCOMPARE(chiSquaredCdf(-1.0, 3), 0.0);
  }

  void tableValues() {
    // Upper 5 % and 1 % points (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.4).
    QVERIFY(std::abs(chiSquaredQuantile(0.95, 1) - 3.841) < 1e-3);
    QVERIFY(std::abs(chiSquaredQuantile(0.95, 4) - 9.488) < 1e-3);
    QVERIFY(std::abs(chiSquaredQuantile(0.99, 10) - 23.209) < 1e-3);
    QVERIFY(std::abs(chiSquaredQuantile(0.95, 100) - 124.342) < 1e-3);
    QVERIFY(std::abs(chiSquaredQuantile(0.05, 100) - 77.929) < 1e-3);
    // The median of chi-squared(k) is about k (1 - 2 / (9k))^3.
    QVERIFY(std::abs(chiSquaredQuantile(0.5, 199) - 199 * std::pow(1 - 2.0 / (9 * 199), 3)) < 0.01);
  }

  void quantileInvertsTheCdf() {
    for (const int k : {1, 2, 3, 7, 50, 199})
      for (const double p : {0.001, 0.1, 0.5, 0.9, 0.95, 0.999})
        QVERIFY(std::abs(chiSquaredCdf(chiSquaredQuantile(p, k), k) - p) < 1e-10);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, chiSquaredQuantile(1.0, 3));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, chiSquaredCdf(1.0, 0));
  }
};

QTEST_APPLESS_MAIN(ChiSquaredTest)
#include "ChiSquaredTest.moc"
