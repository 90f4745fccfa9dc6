#include "core/fit/MeasurementEnergy.h"

#include "FitTestSupport.h"

#include <QtTest>
#include <algorithm>

using namespace mensura;

namespace {
// Linearisations of every toy measurement at the toy mesh, with targets value * factor.
struct Setup {
  test::MeasuredToy toy = test::measuredToy();
  std::vector<Linearisation> lins;
  std::vector<double> targets;
  Setup(double factor) {
    for (int i = 0; i < toy.measurer->count(); ++i) {
      lins.push_back(toy.measurer->linearise(i, toy.mesh.vertices));
      targets.push_back(lins.back().value * (factor + 0.01 * i));
    }
  }
};
// Relative difference between E_m's gradient at p and central finite differences.
double gradientError(const MeasurementEnergy& e, const Vertices& p) {
  Vertices analytic;
  e.value(p, analytic);
  const Vertices numeric = test::numericGradient([&](const Vertices& x) { return e.value(x); }, p, 1e-4);
  return test::relativeDifference(analytic, numeric);
}
} // namespace

class MeasurementEnergyTest : public QObject {
  Q_OBJECT
private slots:
  void zeroAtTheLinearisationWhenTargetsAreMet() {
    Setup s(1.0);
    for (std::size_t i = 0; i < s.targets.size(); ++i)
      s.targets[i] = s.lins[i].value;
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    QVERIFY(!e.empty());
    const double value = e.value(e.gather(s.toy.mesh.vertices));
    QVERIFY(value < 1e-12); // rounding of (|d|^2 - t^2) only
  }

  // Every target off by the relative error eps gives, to first order, negligibleValue(eps).
  void negligibleValueIsTheEnergyOfARelativeLengthError() {
    Setup s(1.0);
    const double eps = 1e-6;
    for (std::size_t i = 0; i < s.targets.size(); ++i)
      s.targets[i] = s.lins[i].value * (1.0 + eps);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    const double value = e.value(e.gather(s.toy.mesh.vertices));
    const double negligible = e.negligibleValue(eps);
    QVERIFY2(std::abs(value - negligible) < 1e-5 * negligible,
             qPrintable(QString("%1 vs %2").arg(value).arg(negligible)));
    QCOMPARE(e.negligibleValue(0.0), 0.0);
  }

  void matchesThePapersFormulaTermByTerm() {
    Setup s(1.02);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    const Vertices& v = s.toy.mesh.vertices;
    double expected = 0.0;
    for (std::size_t m = 0; m < s.lins.size(); ++m) {
      const Linearisation& lin = s.lins[m];
      for (const Segment& seg : lin.segments) {
        const double lt = s.targets[m] * lin.segmentLength(seg, v) / lin.value; // l_t(e)
        const Eigen::Vector3d d = seg.to.position(v) - seg.from.position(v);
        const double sq = lin.axis ? std::pow(lin.axis->dot(d), 2) : d.squaredNorm();
        expected += std::pow(sq - lt * lt, 2);
      }
    }
    const double value = e.value(e.gather(v));
    QVERIFY(std::abs(value - expected) < 1e-10 * expected);
  }

  void everyKindIsInTheEnergy() {
    Setup s(1.0);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    std::vector<int> termsPerMeasurement(s.lins.size(), 0);
    std::vector<int> guardsPerMeasurement(s.lins.size(), 0);
    bool interpolated = false, projected = false;
    for (const MeasurementEnergy::Term& t : e.terms()) {
      ++(t.guard ? guardsPerMeasurement : termsPerMeasurement)[std::size_t(t.measurement)];
      interpolated |= t.weight[0] != 0.0 && t.weight[1] != 0.0; // a hull point inside an edge
      projected |= t.alongAxis;
    }
    bool guarded = false;
    for (std::size_t m = 0; m < s.lins.size(); ++m) {
      QCOMPARE(termsPerMeasurement[m], int(s.lins[m].segments.size()));
      QCOMPARE(guardsPerMeasurement[m], int(s.lins[m].floorGuard.size()));
      guarded |= !s.lins[m].floorGuard.empty(); // the stature stands on the toy's flat sole
    }
    QVERIFY(guarded);
    QVERIFY(interpolated);
    QVERIFY(projected);
  }

  void gradientAgreesWithFiniteDifferences() {
    Setup s(1.03);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    Vertices p = e.gather(s.toy.mesh.vertices);
    std::mt19937 rng(1);
    std::normal_distribution<double> normal(0.0, 0.5);
    for (Eigen::Index i = 0; i < p.size(); ++i)
      p.data()[i] += normal(rng); // away from the linearisation point
    QVERIFY2(gradientError(e, p) < 1e-6, qPrintable(QString::number(gradientError(e, p))));
  }

  // Per measurement, every segment off by the same share costs the measurement's own error
  // squared (mm^2), to first order.
  void perMeasurementWeightingCostsEachErrorInMillimetres() {
    Setup s(1.0);
    for (std::size_t i = 0; i < s.lins.size(); ++i) {
      if (!s.lins[i].floorGuard.empty() || !(s.lins[i].value > 0.0)) continue; // guards add terms
      const double error = 1e-4 * s.lins[i].value; // small, so first order holds
      const MeasurementEnergy e({s.lins[i]}, {s.lins[i].value + error}, s.toy.mesh.vertices,
                                EnergyWeighting::PerMeasurement);
      const double expected = error * error;
      const double value = e.value(e.gather(s.toy.mesh.vertices));
      QVERIFY2(std::abs(value / expected - 1.0) < 1e-3,
               qPrintable(QString("measurement %1: %2 against %3").arg(i).arg(value).arg(expected)));
    }
    // Its gradient is still the energy's (to the finite differences' 1e-5 here: the terms'
    // scales differ by 10^4, so the smaller ones' rounding shows).
    Setup off(1.03);
    const MeasurementEnergy e(off.lins, off.targets, off.toy.mesh.vertices,
                              EnergyWeighting::PerMeasurement);
    const Vertices p = e.gather(off.toy.mesh.vertices);
    QVERIFY2(gradientError(e, p) < 1e-4, qPrintable(QString::number(gradientError(e, p))));
  }

  void residualsAndTheirGradients() {
    Setup s(0.97);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    const Vertices p = e.gather(s.toy.mesh.vertices);
    std::vector<MeasurementEnergy::Residual> r;
    e.residuals(p, r);
    QCOMPARE(r.size(), e.terms().size());
    double sum = 0.0;
    for (const auto& x : r)
      sum += x.value * x.value;
    QVERIFY(std::abs(sum - e.value(p)) < 1e-12 * sum);
    // dr/dd against differences of d for a few terms, including a height and a hull segment.
    for (std::size_t t = 0; t < e.terms().size(); t += 17) {
      const MeasurementEnergy::Term& term = e.terms()[t];
      if (term.guard) continue; // guardsKeepTheFloorUnderTheHeight checks those
      const Eigen::Vector3d d = e.difference(term, p);
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d up = d, down = d;
        up(c) += 1e-4;
        down(c) -= 1e-4;
        const auto res = [&](const Eigen::Vector3d& x) {
          return (term.alongAxis ? std::pow(term.axis.dot(x), 2) : x.squaredNorm()) -
                 term.targetSquared;
        };
        QVERIFY(std::abs((res(up) - res(down)) / 2e-4 - r[t].dd(c)) < 1e-6 * (1 + d.norm()));
      }
    }
  }

  // A floor guard costs nothing while its vertex stays above the floor vertex and, below it,
  // (2 l_t h)^2 for a depth h: as much as the height being off by h. Its gradient agrees with
  // finite differences on both sides.
  void guardsKeepTheFloorUnderTheHeight() {
    Setup s(1.0);
    std::size_t stature = 0;
    while (s.lins[stature].floorGuard.empty())
      ++stature;
    const Linearisation& lin = s.lins[stature];
    const MeasurementEnergy e({lin}, {lin.value}, s.toy.mesh.vertices);
    Vertices p = e.gather(s.toy.mesh.vertices);
    QVERIFY(e.value(p) < 1e-12); // target met, every guard above the floor
    const int floor = lin.segments.front().from.a;
    const int sinking = lin.floorGuard.front();
    const auto compact = [&](int v) {
      return int(std::lower_bound(e.vertices().begin(), e.vertices().end(), v) -
                 e.vertices().begin());
    };
    const Eigen::Vector3d up = *lin.axis;
    const double above = up.dot(p.row(compact(sinking)) - p.row(compact(floor)));
    const double depth = 0.25;
    p.row(compact(sinking)) -= (above + depth) * up.transpose(); // 0.25 mm below the floor
    // The others 0.5 mm above it: a guard level with the floor sits on the kink of min(0, .),
    // where finite differences see one side only.
    for (const int v : lin.floorGuard)
      if (v != sinking)
        p.row(compact(v)) += (0.5 - up.dot(p.row(compact(v)) - p.row(compact(floor)))) *
                             up.transpose();
    const double expected = std::pow(2.0 * lin.value * depth, 2);
    QVERIFY2(std::abs(e.value(p) - expected) < 1e-9 * expected,
             qPrintable(QString("%1 vs %2").arg(e.value(p)).arg(expected)));
    // The measured lengths ignore guards: the height's own segment did not change.
    QVERIFY(std::abs(e.lengths(p)(0) - lin.value) < 1e-9);
    Vertices analytic;
    e.value(p, analytic);
    const Vertices numeric =
        test::numericGradient([&](const Vertices& x) { return e.value(x); }, p, 1e-5);
    QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-6,
             qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
    QVERIFY(analytic.row(compact(sinking)).dot(up) < 0.0); // raising it lowers the energy
  }

  // lengths() sums each measurement's segments; lengthsSettled compares their change with
  // the tolerance plus a share of the largest misfit, and the energy's fall with the share.
  void lengthsAndTheirSettling() {
    Setup s(1.02);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    const Eigen::VectorXd at = e.lengths(e.gather(s.toy.mesh.vertices));
    Eigen::VectorXd values(Eigen::Index(s.lins.size())), targets = values;
    for (std::size_t m = 0; m < s.lins.size(); ++m) {
      values(Eigen::Index(m)) = s.lins[m].value;
      targets(Eigen::Index(m)) = s.targets[m];
    }
    QVERIFY((at - values).cwiseAbs().maxCoeff() < 1e-9 * values.maxCoeff());
    const double misfit = (values - targets).cwiseAbs().maxCoeff();
    Eigen::VectorXd moved = values;
    moved(1) += 0.5 * (1e-3 + 0.01 * misfit);
    QVERIFY(e.lengthsSettled(values, moved, 10.0, 9.95, 1e-3, 0.01));
    QVERIFY(!e.lengthsSettled(values, moved, 10.0, 9.8, 1e-3, 0.01)); // E fell by 2%
    moved(1) = values(1) + 2.0 * (1e-3 + 0.01 * misfit);
    QVERIFY(!e.lengthsSettled(values, moved, 10.0, 9.95, 1e-3, 0.01));
    QVERIFY(!e.lengthsSettled(values.head(2), values, 10.0, 9.95, 1e-3, 0.01)); // sizes differ
  }

  void gatherAndScatterUseTheTouchedVertices() {
    Setup s(1.0);
    const MeasurementEnergy e(s.lins, s.targets, s.toy.mesh.vertices);
    QVERIFY(std::is_sorted(e.vertices().begin(), e.vertices().end()));
    QVERIFY(e.vertexCount() < s.toy.mesh.vertexCount() / 2);
    const Vertices compact = e.gather(s.toy.mesh.vertices);
    Vertices mesh = Vertices::Zero(s.toy.mesh.vertexCount(), 3);
    e.scatterAdd(compact, mesh);
    for (int i = 0; i < e.vertexCount(); ++i)
      QVERIFY(mesh.row(e.vertices()[std::size_t(i)]) == s.toy.mesh.vertices.row(e.vertices()[std::size_t(i)]));
    QCOMPARE(mesh.rowwise().norm().cwiseSign().sum(), double(e.vertexCount()));
  }

  void emptyAndZeroLengthMeasurementsContributeNothing() {
    const MeasurementEnergy empty({Linearisation{}}, {100.0}, Vertices::Zero(3, 3));
    QVERIFY(empty.empty());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MeasurementEnergy({Linearisation{}}, {}, Vertices::Zero(3, 3)));
  }
};

QTEST_APPLESS_MAIN(MeasurementEnergyTest)
#include "MeasurementEnergyTest.moc"
