// makehuman::Random, the generator that makes a seed give the same population everywhere:
// xoshiro256** seeded through SplitMix64, against values computed by an independent (Python)
// implementation of both; uniforms in range; normals with mean 0 and SD 1; truncated normals
// inside their bounds, and clamped when the bounds are out of reach.
#include "core/population/makehuman/Random.h"

#include <QtTest>

#include <cmath>

using mensura::makehuman::Random;

class MakeHumanRandomTest : public QObject {
  Q_OBJECT
private slots:
  void theSequenceOfAKnownSeed() {
    Random zero(0);
    QCOMPARE(zero.nextU64(), 0x99ec5f36cb75f2b4ULL);
    QCOMPARE(zero.nextU64(), 0xbf6e1f784956452aULL);
    QCOMPARE(zero.nextU64(), 0x1a5f849d4933e6e0ULL);
    Random fortyTwo(42);
    QCOMPARE(fortyTwo.uniform(), 0.08386297105988216); // (0x15780b2e0c2ec716 >> 11) / 2^53
  }

  void uniformsStayInTheirRange() {
    Random r(7);
    for (int i = 0; i < 10000; ++i) {
      const double u = r.uniform();
      QVERIFY(u >= 0.0 && u < 1.0);
      const double w = r.uniform(-3.0, 5.0);
      QVERIFY(w >= -3.0 && w < 5.0);
    }
  }

  void normalsHaveMeanZeroAndSdOne() {
    Random r(11);
    const int n = 200000;
    double sum = 0, squares = 0;
    for (int i = 0; i < n; ++i) {
      const double x = r.normal();
      sum += x;
      squares += x * x;
    }
    const double mean = sum / n, sd = std::sqrt(squares / n - mean * mean);
    QVERIFY2(std::abs(mean) < 0.01, qPrintable(QString::number(mean))); // 4.5 standard errors
    QVERIFY2(std::abs(sd - 1.0) < 0.01, qPrintable(QString::number(sd)));
    Random s(11);
    QVERIFY(std::abs(s.normal(170.0, 0.0) - 170.0) == 0.0); // SD 0: the mean
  }

  void truncatedNormalsKeepTheirBounds() {
    Random r(3);
    for (int i = 0; i < 5000; ++i) {
      const double x = r.truncatedNormal(0.0, 1.0, -0.5, 1.5);
      QVERIFY(x >= -0.5 && x <= 1.5);
    }
    // Ten SD away: no draw lands there in 64 tries, so the mean is clamped to the bounds.
    QCOMPARE(r.truncatedNormal(0.0, 1.0, 10.0, 11.0), 10.0);
  }
};

QTEST_APPLESS_MAIN(MakeHumanRandomTest)
#include "MakeHumanRandomTest.moc"
