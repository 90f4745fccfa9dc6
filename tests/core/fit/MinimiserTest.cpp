#include "core/fit/Minimiser.h"

#include "core/common/Cancellation.h"

#include <QtTest>

using namespace mensura;

namespace {
// An ill-conditioned quartic with its minimum (value 0) at x = (1, 2, ..., n).
double quartic(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  g.resize(x.size());
  double e = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double w = std::pow(10.0, double(i) / 2.0);
    const double d = x(i) - double(i + 1);
    e += w * (d * d + d * d * d * d);
    g(i) = w * (2 * d + 4 * d * d * d);
  }
  return e;
}
} // namespace

class MinimiserTest : public QObject {
  Q_OBJECT
private slots:
  void findsTheMinimum() {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
    TerminationCriteria c;
    c.maxIterations = 500;
    c.relativeEnergyTolerance = 0.0;
    c.gradientTolerance = 1e-12;
    const MinimiserReport r = minimiseLbfgs(quartic, x, c);
    for (Eigen::Index i = 0; i < x.size(); ++i)
      QVERIFY(std::abs(x(i) - double(i + 1)) < 1e-6);
    QVERIFY(r.energy < 1e-10);
    QVERIFY(r.iterations > 0 && r.iterations < 500);
  }

  void stopsAtTheIterationLimitAndReportsEveryIteration() {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
    TerminationCriteria c;
    c.maxIterations = 7;
    c.relativeEnergyTolerance = 0.0;
    c.gradientTolerance = 0.0;
    std::vector<int> seen;
    std::vector<double> energies;
    const MinimiserReport r = minimiseLbfgs(quartic, x, c, [&](int i, const Eigen::VectorXd& at, double e) {
      seen.push_back(i);
      energies.push_back(e);
      Eigen::VectorXd g;
      QCOMPARE(quartic(at, g), e);
    });
    QCOMPARE(r.iterations, 7);
    QCOMPARE(seen, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
    for (std::size_t i = 1; i < energies.size(); ++i)
      QVERIFY(energies[i] <= energies[i - 1]); // each accepted step decreases the energy
  }

  // A convergence test ends the optimisation at the iterate it accepts, after the observer.
  void aConvergenceTestStopsIt() {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
    TerminationCriteria c;
    c.maxIterations = 500;
    c.relativeEnergyTolerance = 0.0;
    c.gradientTolerance = 0.0;
    int observed = 0;
    Eigen::VectorXd last;
    const MinimiserReport r = minimiseLbfgs(
        quartic, x, c, [&](int, const Eigen::VectorXd&, double) { ++observed; },
        [&](const Eigen::VectorXd& at) {
          last = at;
          return observed == 4;
        });
    QCOMPARE(r.iterations, 4);
    QVERIFY(x == last);
  }

  void relativeChangeStopsEarlier() {
    const auto offset = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
      return 5.0 + quartic(x, g); // a minimum of 5, so the relative change goes to 0
    };
    TerminationCriteria loose;
    loose.maxIterations = 500;
    loose.relativeEnergyTolerance = 1e-2;
    loose.gradientTolerance = 0.0;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(6);
    const int early = minimiseLbfgs(offset, a, loose).iterations;
    TerminationCriteria tight = loose;
    tight.relativeEnergyTolerance = 1e8 * std::numeric_limits<double>::epsilon();
    Eigen::VectorXd b = Eigen::VectorXd::Zero(6);
    const int late = minimiseLbfgs(offset, b, tight).iterations;
    QVERIFY(early < late);
  }

  void gradientTestIsOnTheScaledEnergy() {
    // Scaling the energy by 1e6 changes neither the path nor where it stops.
    const auto scaled = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
      const double e = quartic(x, g);
      g *= 1e6;
      return 1e6 * e;
    };
    TerminationCriteria c;
    c.gradientTolerance = 1e-6;
    c.relativeEnergyTolerance = 0.0;
    c.maxIterations = 1000;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(4), b = a;
    const MinimiserReport ra = minimiseLbfgs(quartic, a, c);
    const MinimiserReport rb = minimiseLbfgs(scaled, b, c);
    QCOMPARE(ra.iterations, rb.iterations);
    QVERIFY((a - b).norm() < 1e-9);
  }

  void startAtTheMinimumDoesNothing() {
    Eigen::VectorXd x(3);
    x << 1, 2, 3;
    int calls = 0;
    const MinimiserReport r = minimiseLbfgs(quartic, x, {}, [&](int, const Eigen::VectorXd&, double) { ++calls; });
    QCOMPARE(r.iterations, 0);
    QCOMPARE(calls, 0);
    QCOMPARE(r.energy, 0.0);
  }

  void cancellationFromTheObserverPropagates() {
    CancellationSource source;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
    int last = 0;
    QVERIFY_THROWS_EXCEPTION(Cancelled, minimiseLbfgs(quartic, x, {}, [&](int i, const Eigen::VectorXd&, double) {
      last = i;
      if (i == 3) source.cancel();
      source.token().throwIfCancelled();
    }));
    QCOMPARE(last, 3);
  }

  void terminationRules() {
    TerminationCriteria c;
    c.maxIterations = 10;
    c.gradientTolerance = 1e-3;
    c.relativeEnergyTolerance = 1e-4;
    Termination t(c, 100.0);
    QCOMPARE(t.scale(), 0.01);
    QVERIFY(!t.stopAtStart(1.0));
    QVERIFY(t.stopAtStart(0.09)); // 0.09 / 100 < 1e-3
    QVERIFY(!t.stop(1, 50.0, 10.0));
    QVERIFY(t.stop(2, 49.999, 10.0)); // relative change 2e-5
    Termination z(c, 0.0);
    QVERIFY(z.stopAtStart(5.0));
    Termination n(c, 100.0);
    QVERIFY(!n.stop(9, 90.0, 1.0));
    QVERIFY(n.stop(10, 80.0, 1.0)); // the iteration limit
    // A negligible energy stops at once, however much it still changes relatively.
    c.negligibleEnergy = 1e-6;
    QVERIFY(Termination(c, 1e-7).stopAtStart(5.0));
    QVERIFY(!Termination(c, 1e-5).stopAtStart(5.0));
    Termination g(c, 100.0);
    QVERIFY(!g.stop(1, 1e-3, 10.0));
    QVERIFY(g.stop(2, 5e-7, 10.0)); // relative change ~1, but below the floor
  }
};

QTEST_APPLESS_MAIN(MinimiserTest)
#include "MinimiserTest.moc"
