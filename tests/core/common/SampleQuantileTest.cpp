// Sample quantiles against values worked by hand and NumPy's default (linear) definition.
#include "core/common/SampleQuantile.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

class SampleQuantileTest : public QObject {
  Q_OBJECT
private slots:
  void mediansOfOddAndEvenCounts() {
    QCOMPARE(sampleMedian({3.0, 1.0, 2.0}), 2.0);
    QCOMPARE(sampleMedian({4.0, 1.0, 3.0, 2.0}), 2.5);
    QCOMPARE(sampleMedian({7.0}), 7.0);
  }

  void quantilesInterpolateBetweenOrderStatistics() {
    // numpy.quantile([1, 2, 3, 4, 10], [0, .25, .9, 1]) = [1, 2, 7.6, 10]
    const std::vector<double> v{10.0, 1.0, 3.0, 2.0, 4.0};
    QCOMPARE(sampleQuantile(v, 0.0), 1.0);
    QCOMPARE(sampleQuantile(v, 0.25), 2.0);
    QVERIFY(std::abs(sampleQuantile(v, 0.9) - 7.6) < 1e-12);
    QCOMPARE(sampleQuantile(v, 1.0), 10.0);
    QCOMPARE(sampleQuantile(v, 2.0), 10.0); // clamped
  }

  void anEmptySampleGivesWhatTheCallerChose() {
    QVERIFY(std::isnan(sampleMedian({})));
    QCOMPARE(sampleQuantile({}, 0.95, -1.0), -1.0);
  }
};

QTEST_APPLESS_MAIN(SampleQuantileTest)
#include "SampleQuantileTest.moc"
