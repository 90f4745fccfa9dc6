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
  void randomIsFixedForASeed() {
    // Pinned outputs: a change here changes every imported population. The integers are also
    // what an independent (Python) xoshiro256** with SplitMix64 seeding computes.
    Random zero(0);
    QCOMPARE(zero.nextU64(), 0x99ec5f36cb75f2b4ULL);
    QCOMPARE(zero.nextU64(), 0xbf6e1f784956452aULL);
    QCOMPARE(zero.nextU64(), 0x1a5f849d4933e6e0ULL);
    Random r(42);
    QCOMPARE(r.nextU64(), 0x15780b2e0c2ec716ULL);
    QCOMPARE(r.nextU64(), 0x6104d9866d113a7eULL);
    QCOMPARE(r.nextU64(), 0xae17533239e499a1ULL);
    Random q(7);
    QCOMPARE(q.uniform(), 0.7005764821796896);
    QCOMPARE(q.normal(), -0.50013916856663487);
    QCOMPARE(q.normal(), 0.76773758336045661);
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

  void normalsHaveMeanZeroAndUnitSd() {
    Random r(3);
    const int n = 200000;
    double sum = 0, sum2 = 0, tail = 0;
    for (int i = 0; i < n; ++i) {
      const double x = r.normal();
      sum += x;
      sum2 += x * x;
      if (x > 1.96) ++tail;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    QVERIFY2(std::abs(mean) < 0.01, qPrintable(QString::number(mean)));
    QVERIFY2(std::abs(sd - 1.0) < 0.01, qPrintable(QString::number(sd)));
    QVERIFY(std::abs(tail / n - 0.025) < 0.002);
    for (int i = 0; i < 1000; ++i) {
      const double t = r.truncatedNormal(0.9, 0.3, 0.0, 1.0);
      QVERIFY(t >= 0.0 && t <= 1.0);
    }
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
