// The one accepted range of a target (core/model/TargetRange): half the training minimum to
// twice the training maximum, never above 3 m, positive; the reasons name the value and range.
#include "core/model/TargetRange.h"

#include <QtTest>

using namespace mensura;

class TargetRangeTest : public QObject {
  Q_OBJECT
  MeasurementStatistics statistics_;

private slots:
  void initTestCase() {
    statistics_.min = Eigen::Vector2d(1500.0, 700.0);   // stature, waist
    statistics_.max = Eigen::Vector2d(1900.0, 1200.0);
  }

  void fromHalfTheSmallestToTwiceTheLargestBelowThreeMetres() {
    const TargetRange waist = acceptedTargetRange(statistics_, 1);
    QCOMPARE(waist.low, 350.0);
    QCOMPARE(waist.high, 2400.0);
    QCOMPARE(acceptedTargetRange(statistics_, 0).high, 3000.0); // 2 x 1900 capped at 3 m
    QVERIFY(targetRangeProblem(350.0, 1, &statistics_).empty());
    QVERIFY(targetRangeProblem(2400.0, 1, &statistics_).empty());
  }

  void refusalsSayWhy() {
    QCOMPARE(targetRangeProblem(-1.0, 1, &statistics_), std::string("must be positive"));
    QCOMPARE(targetRangeProblem(std::nan(""), 1, &statistics_), std::string("must be positive"));
    QVERIFY(targetRangeProblem(50000.0, 0, nullptr).find("more than 3 m") != std::string::npos);
    const std::string small = targetRangeProblem(100.0, 1, &statistics_);
    QVERIFY2(small.find("is absurd for this model (100 mm; its training subjects range 700 mm "
                        "to 1200 mm, and Mensura accepts 350 mm to 2400 mm)") == 0,
             small.c_str());
    // Without statistics only the positive and 3 m limits hold.
    QVERIFY(targetRangeProblem(100.0, 1, nullptr).empty());
  }
};

QTEST_APPLESS_MAIN(TargetRangeTest)
#include "TargetRangeTest.moc"
