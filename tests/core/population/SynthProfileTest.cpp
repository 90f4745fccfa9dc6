// synth::Profiles, the monotone cubic profiles of the synthetic body: through every knot, never
// past its neighbours between knots, constant beyond the ends, derivatives that match finite
// differences, and channels evaluated together equal to each alone.
#include "core/population/synthetic/Profile.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace mensura::synth;

namespace {
const std::vector<double> xs{0.0, 1.0, 2.5, 3.0, 5.0};
const std::vector<double> rising{0.0, 0.1, 2.0, 2.05, 4.0}; // monotone, with a sharp step
const std::vector<double> bump{1.0, 3.0, 3.0, 0.5, 0.5};    // up, flat, down, flat

Profile1 one(const std::vector<double>& ys) {
  std::vector<Profile1::Values> v;
  for (const double y : ys) v.push_back({y});
  return Profile1(xs, v);
}
} // namespace

class SynthProfileTest : public QObject {
  Q_OBJECT
private slots:
  void passesThroughEveryKnot() {
    const Profile1 p = one(rising);
    for (std::size_t k = 0; k < xs.size(); ++k)
      QVERIFY(std::abs(p.evaluate(xs[k])[0] - rising[k]) < 1e-12);
  }

  void neverOvershootsBetweenKnots() {
    for (const auto& ys : {rising, bump}) {
      const Profile1 p = one(ys);
      for (std::size_t k = 0; k + 1 < xs.size(); ++k)
        for (int i = 1; i < 50; ++i) {
          const double x = xs[k] + (xs[k + 1] - xs[k]) * i / 50.0;
          const double y = p.evaluate(x)[0];
          QVERIFY2(y >= std::min(ys[k], ys[k + 1]) - 1e-12 && y <= std::max(ys[k], ys[k + 1]) + 1e-12,
                   qPrintable(QString("x %1: %2").arg(x).arg(y)));
        }
    }
  }

  void constantBeyondTheEnds() {
    const Profile1 p = one(bump);
    Profile1::Values slope;
    QCOMPARE(p.evaluate(-4.0, &slope)[0], 1.0);
    QCOMPARE(slope[0], 0.0);
    QCOMPARE(p.evaluate(9.0, &slope)[0], 0.5);
    QCOMPARE(slope[0], 0.0);
    const Profile1 single({2.0}, {{7.0}});
    QCOMPARE(single.evaluate(-1.0)[0], 7.0);
    QCOMPARE(single.evaluate(5.0)[0], 7.0);
  }

  void derivativesMatchFiniteDifferences() {
    const Profile1 p = one(rising);
    for (const double x : {0.3, 1.7, 2.7, 4.2}) {
      Profile1::Values slope;
      p.evaluate(x, &slope);
      const double h = 1e-6;
      const double fd = (p.evaluate(x + h)[0] - p.evaluate(x - h)[0]) / (2 * h);
      QVERIFY2(std::abs(slope[0] - fd) < 1e-6 * std::max(1.0, std::abs(fd)),
               qPrintable(QString("x %1: %2 vs %3").arg(x).arg(slope[0]).arg(fd)));
    }
  }

  void channelsTogetherEqualEachAlone() {
    std::vector<Profiles<5>::Values> v;
    for (std::size_t k = 0; k < xs.size(); ++k)
      v.push_back({rising[k], bump[k], -rising[k], 2 * bump[k], 1.0});
    const Profiles<5> together(xs, v);
    const Profile1 a = one(rising), b = one(bump);
    for (const double x : {-1.0, 0.5, 2.0, 2.75, 4.9, 6.0}) {
      const auto t = together.evaluate(x);
      QVERIFY(std::abs(t[0] - a.evaluate(x)[0]) < 1e-12);
      QVERIFY(std::abs(t[1] - b.evaluate(x)[0]) < 1e-12);
      QVERIFY(std::abs(t[2] + a.evaluate(x)[0]) < 1e-12);
      QVERIFY(std::abs(t[3] - 2 * b.evaluate(x)[0]) < 1e-12);
      QVERIFY(std::abs(t[4] - 1.0) < 1e-12);
    }
  }
};

QTEST_APPLESS_MAIN(SynthProfileTest)
#include "SynthProfileTest.moc"
