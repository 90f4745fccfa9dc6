// errorStatistics: mean, sample SD (n - 1) and maximum of absolute errors, skipping NaN ("not
// measured"), against values worked by hand.
#include "core/eval/ErrorStatistics.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace mensura::eval;

class ErrorStatisticsTest : public QObject {
  Q_OBJECT
private slots:
  void knownValues() {
    // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squares 32, sample SD sqrt(32 / 7).
    const ErrorStatistics s = errorStatistics({2, 4, 4, 4, 5, 5, 7, 9});
    QCOMPARE(s.count, 8);
    QCOMPARE(s.mean, 5.0);
    QVERIFY(std::abs(s.std - std::sqrt(32.0 / 7.0)) < 1e-12);
    QCOMPARE(s.max, 9.0);
  }

  void notMeasuredValuesAreSkipped() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const ErrorStatistics s = errorStatistics({nan, 1.0, nan, 3.0});
    QCOMPARE(s.count, 2);
    QCOMPARE(s.mean, 2.0);
    QVERIFY(std::abs(s.std - std::sqrt(2.0)) < 1e-12);
    QCOMPARE(s.max, 3.0);
  }

  void fewValues() {
    const ErrorStatistics none = errorStatistics({});
    QCOMPARE(none.count, 0);
    QCOMPARE(none.mean, 0.0);
    QCOMPARE(none.max, 0.0);
    const ErrorStatistics one = errorStatistics({0.25});
    QCOMPARE(one.count, 1);
    QCOMPARE(one.mean, 0.25);
    QCOMPARE(one.std, 0.0); // no spread from one value
    QCOMPARE(one.max, 0.25);
  }
};

QTEST_APPLESS_MAIN(ErrorStatisticsTest)
#include "ErrorStatisticsTest.moc"
