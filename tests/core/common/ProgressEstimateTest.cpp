// Rate and time left from known counts and times; nothing from too little data; durations
// written as people read them.
#include "core/common/ProgressEstimate.h"

#include <QtTest>

using namespace mensura;

class ProgressEstimateTest : public QObject {
  Q_OBJECT
private slots:
  void rateAndTimeLeft() {
    const auto e = estimateProgress(50, 200, 10.0);
    QVERIFY(e);
    QCOMPARE(e->perSecond, 5.0);
    QCOMPARE(e->secondsLeft.value(), 30.0);
    QVERIFY(!estimateProgress(200, 200, 40.0)->secondsLeft); // done
    QVERIFY(!estimateProgress(7, 0, 2.0)->secondsLeft);      // no total known
    QCOMPARE(estimateProgress(7, 0, 2.0)->perSecond, 3.5);
  }

  void countsFromTheFirstReport() {
    // 10 were done before the first report; 40 more in 8 s.
    const auto e = estimateProgress(50, 200, 8.0, 10);
    QCOMPARE(e->perSecond, 5.0);
    QCOMPARE(e->secondsLeft.value(), 30.0);
    QVERIFY(!estimateProgress(10, 200, 8.0, 10));
  }

  void nothingFromTooLittle() {
    QVERIFY(!estimateProgress(0, 100, 30.0));
    QVERIFY(!estimateProgress(3, 100, 0.05));
  }

  void durations() {
    QCOMPARE(formatDuration(0.42), std::string("0.4 s"));
    QCOMPARE(formatDuration(12.4), std::string("12 s"));
    QCOMPARE(formatDuration(185), std::string("3 min 05 s"));
    QCOMPARE(formatDuration(59.7), std::string("1 min 00 s"));
    QCOMPARE(formatDuration(7260), std::string("2 h 01 min"));
  }
};

QTEST_APPLESS_MAIN(ProgressEstimateTest)
#include "ProgressEstimateTest.moc"
