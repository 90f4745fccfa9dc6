#include "render/ColourMaps.h"

#include <QtTest>
#include <cmath>
#include <limits>

using namespace mensura::render;

class ColourMapsTest : public QObject {
  Q_OBJECT
private slots:
  void divergingIsCentredAndSymmetric() {
    const Rgb zero = divergingColour(0.0, 10.0);
    // The centre is a light neutral: all channels high and close together.
    QVERIFY(zero[0] > 200 && zero[1] > 200 && zero[2] > 200);
    QVERIFY(std::abs(zero[0] - zero[2]) < 20);
    const Rgb low = divergingColour(-10.0, 10.0), high = divergingColour(10.0, 10.0);
    QVERIFY(low[2] > low[0] + 100);   // blue end
    QVERIFY(high[0] > high[2] + 100); // red end
    // Mirror symmetry of lightness around zero (Moreland's map is designed so).
    for (const double v : {2.0, 5.0, 8.0}) {
      const Rgb a = divergingColour(-v, 10.0), b = divergingColour(v, 10.0);
      const double la = 0.3 * a[0] + 0.59 * a[1] + 0.11 * a[2];
      const double lb = 0.3 * b[0] + 0.59 * b[1] + 0.11 * b[2];
      QVERIFY2(std::abs(la - lb) < 25, qPrintable(QString("v=%1 %2 %3").arg(v).arg(la).arg(lb)));
    }
  }
  void divergingClampsAndScalesWithRange() {
    QCOMPARE(divergingColour(50.0, 10.0), divergingColour(10.0, 10.0));
    QCOMPARE(divergingColour(-50.0, 10.0), divergingColour(-10.0, 10.0));
    QCOMPARE(divergingColour(5.0, 10.0), divergingColour(0.5, 1.0));
  }
  void nanIsGrey() {
    const Rgb nan = divergingColour(std::numeric_limits<double>::quiet_NaN(), 10.0);
    QCOMPARE(nan[0], nan[1]);
    QCOMPARE(nan[1], nan[2]);
    QCOMPARE(divergingColour(1.0, std::numeric_limits<double>::quiet_NaN()),
             divergingColour(1.0, 1.0));
  }
  void nanGuardMarksEveryNonFiniteValue() {
    Eigen::VectorXd v(5);
    v << 1.0, std::numeric_limits<double>::infinity(), -2.0,
        std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity();
    QCOMPARE(markNonFinite(v), 3);
    QCOMPARE(v[0], 1.0);
    QCOMPARE(v[2], -2.0);
    QVERIFY(std::isnan(v[1]) && std::isnan(v[3]) && std::isnan(v[4]));
  }
  void symmetricRangeIgnoresNanAndOneOutlier() {
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(1000, -5.0, 4.0);
    v[10] = std::numeric_limits<double>::quiet_NaN();
    v[20] = 1e6; // one wild vertex must not wash out the map
    const double r = symmetricRange(v);
    QVERIFY2(r > 4.8 && r <= 5.0, qPrintable(QString::number(r)));
    QCOMPARE(symmetricRange(Eigen::VectorXd::Zero(10), 0.5), 0.5);
    QCOMPARE(symmetricRange(Eigen::VectorXd(), 0.5), 0.5);
  }
  void niceNumbers() {
    QCOMPARE(niceNumberAbove(0.7), 1.0);
    QCOMPARE(niceNumberAbove(1.0), 1.0);
    QCOMPARE(niceNumberAbove(1.3), 2.0);
    QCOMPARE(niceNumberAbove(2.2), 2.5);
    QCOMPARE(niceNumberAbove(3.0), 5.0);
    QCOMPARE(niceNumberAbove(48.97), 50.0);
    QCOMPARE(niceNumberAbove(51.0), 100.0);
    QCOMPARE(niceNumberAbove(0.0123), 0.02);
    QCOMPARE(niceNumberAbove(0.021), 0.025);
  }
  void errorColoursGoFromGreenToRed() {
    const ErrorScale scale{1.0, 10.0};
    const Rgb met = errorColour(0.5, scale), bad = errorColour(25.0, scale);
    QVERIFY(met[1] > met[0] + 80);                               // green
    QVERIFY(bad[0] > bad[1] + 100);                              // red
    QCOMPARE(errorColour(-3.0, scale), errorColour(3.0, scale)); // sign does not matter
    const Rgb mid = errorColour(5.5, scale);                     // yellow half way
    QVERIFY(mid[0] > 200 && mid[1] > 150 && mid[2] < 100);
    QCOMPARE(errorColour(std::numeric_limits<double>::quiet_NaN(), scale)[1] < 100, true);
  }
};

QTEST_APPLESS_MAIN(ColourMapsTest)
#include "ColourMapsTest.moc"
