#include "core/fit/VertexFit.h"

#include "FitTestSupport.h"
#include "core/measure/EnclosedVolume.h"

#include <QtTest>

using namespace mensura;

namespace {
// The toy mesh as the stage-1 shape, every measurement asked to change a little.
struct Problem {
  test::MeasuredToy toy;
  MeshTopology topology;
  SmoothnessEnergy smoothness;
  SmoothnessSolver solver;
  std::vector<double> goal;
  explicit Problem(int vertices = 1200)
      : toy(test::measuredToy(vertices)), topology(toy.mesh.faces), smoothness(topology),
        solver(smoothness) {
    const Eigen::VectorXd now = toy.measurer->measureAll(toy.mesh.vertices);
    for (int i = 0; i < now.size(); ++i) {
      const MeasurementKind kind = toy.set.measurements[std::size_t(i)].kind();
      const bool stiff = kind == MeasurementKind::Euclidean || kind == MeasurementKind::Height;
      goal.push_back(stiff ? now(i) + 3.0 : now(i) * 1.004);
    }
  }
  MeasurementEnergy energyAt(const Vertices& x) const {
    std::vector<Linearisation> lins;
    for (int i = 0; i < toy.measurer->count(); ++i)
      lins.push_back(toy.measurer->linearise(i, x));
    return MeasurementEnergy(lins, goal, x);
  }
};
} // namespace

class VertexFitTest : public QObject {
  Q_OBJECT
private slots:
  void energyAndGradientAgreeWithFiniteDifferences() {
    const Problem p(1000);
    const MeasurementEnergy energy = p.energyAt(p.toy.mesh.vertices);
    const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.1);
    Vertices x = p.toy.mesh.vertices;
    std::mt19937 rng(2);
    std::normal_distribution<double> normal(0.0, 0.3);
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x.data()[i] += normal(rng);
    Vertices analytic;
    const double e = fit.energy(x, analytic);
    QCOMPARE(e, fit.energy(x));
    const Vertices numeric =
        test::numericGradient([&](const Vertices& v) { return fit.energy(v); }, x, 1e-4);
    QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-6,
             qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
    // E = (1 - lambda) E_m + lambda E_s
    const double expected = 0.9 * energy.value(energy.gather(x)) +
                            0.1 * p.smoothness.value(x - p.toy.mesh.vertices);
    QVERIFY(std::abs(e - expected) < 1e-12 * expected);
  }

  void gaussNewtonReachesTheTargets() {
    const Problem p;
    Vertices x = p.toy.mesh.vertices;
    for (int r = 0; r < 3; ++r) {
      const MeasurementEnergy energy = p.energyAt(x);
      const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.1);
      const double before = fit.energy(x);
      const MinimiserReport report = fit.minimiseGaussNewton(x, {});
      QVERIFY(report.iterations > 0 || r > 0);
      QVERIFY(report.energy <= before);
    }
    const Eigen::VectorXd achieved = p.toy.measurer->measureAll(x);
    for (int i = 0; i < achieved.size(); ++i) {
      const MeasurementDefinition& m = p.toy.set.measurements[std::size_t(i)];
      const double error = std::abs(achieved(i) - p.goal[std::size_t(i)]);
      const bool stiff = m.kind() == MeasurementKind::Euclidean || m.kind() == MeasurementKind::Height;
      QVERIFY2(error < (stiff ? 1e-3 : 0.5), qPrintable(QString::fromStdString(m.name) + ": " +
                                                          QString::number(error)));
    }
  }

  // A body mass 0.8 % above the toy's (its other targets alone add 0.1-0.5 %), with every
  // other target: both solvers meet it with the rest, and the mass term's gradient agrees with
  // central differences.
  void meetsABodyMass() {
    const Problem p(1000);
    const MassDefinition density{1010.0};
    const double now = density.kilogramsPerCubicMillimetre() *
                       enclosedVolume(p.toy.mesh.faces, p.toy.mesh.vertices);
    const MassEnergy mass(p.toy.mesh.faces, density, 1.008 * now, EnergyWeighting::Paper);
    {
      const MeasurementEnergy energy = p.energyAt(p.toy.mesh.vertices);
      const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.1,
                          &mass);
      Vertices x = p.toy.mesh.vertices + test::randomDisplacement(p.toy.mesh.vertices.rows(), 4);
      Vertices analytic;
      fit.energy(x, analytic);
      const Vertices numeric =
          test::numericGradient([&](const Vertices& v) { return fit.energy(v); }, x, 1e-4);
      QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-6,
               qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
    }
    for (const bool gaussNewton : {true, false}) {
      Vertices x = p.toy.mesh.vertices;
      for (int r = 0; r < 3; ++r) {
        const MeasurementEnergy energy = p.energyAt(x);
        const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices,
                            0.1, &mass);
        TerminationCriteria criteria;
        criteria.maxIterations = 2000;
        if (gaussNewton)
          fit.minimiseGaussNewton(x, criteria);
        else
          fit.minimiseLbfgs(x, criteria);
      }
      const double error = mass.massOf(x) / (1.008 * now) - 1.0;
      QVERIFY2(std::abs(error) < 1e-4, qPrintable(QString("%1: %2").arg(gaussNewton).arg(error)));
      const Eigen::VectorXd achieved = p.toy.measurer->measureAll(x);
      for (int i = 0; i < achieved.size(); ++i)
        QVERIFY2(std::abs(achieved(i) / p.goal[std::size_t(i)] - 1.0) < 2e-3,
                 qPrintable(QString::fromStdString(p.toy.set.measurements[std::size_t(i)].name)));
    }
  }

  void gaussNewtonAndLbfgsAgree() {
    // Small enough (98 vertices) for L-BFGS to converge all the way.
    const TriangleMesh mesh = cappedCylinder(100.0, 300.0, 12, 8);
    MeasurementSet set;
    set.measurements = {
        test::toyDefinition("euclidean", EuclideanDefinition{12, 6 * 12 + 6}),
        test::toyDefinition("height", HeightDefinition{8 * 12 + 1, -1}),
        test::toyDefinition("circumference",
                            CircumferenceDefinition{4 * 12, Eigen::Vector3d(0.1, 1, 0), {}, -1}),
        test::toyDefinition("geodesic", GeodesicDefinition{12, 6 * 12 + 3}),
    };
    const Measurer measurer(mesh.faces, set);
    std::vector<Linearisation> lins;
    std::vector<double> goal;
    for (int i = 0; i < measurer.count(); ++i) {
      lins.push_back(measurer.linearise(i, mesh.vertices));
      goal.push_back(lins.back().value * 1.01 + 1.0);
    }
    // The height's floor guards are one-sided (no energy while the sole stays above the
    // floor), which leaves the minimum flat along the sole: the solvers then agree on the
    // energy but not on the point. The minimiser is compared on the smooth energy, and the
    // energies with the guards.
    std::vector<Linearisation> smooth = lins;
    for (Linearisation& lin : smooth)
      lin.floorGuard.clear();
    const MeasurementEnergy energy(smooth, goal, mesh.vertices);
    const MeshTopology topology(mesh.faces);
    const SmoothnessEnergy smoothness(topology);
    const SmoothnessSolver solver(smoothness);
    const VertexFit fit(topology, smoothness, &solver, energy, mesh.vertices, 0.1);
    TerminationCriteria tight;
    tight.maxIterations = 200;
    tight.relativeEnergyTolerance = 0.0;
    tight.gradientTolerance = 1e-13;
    Vertices gn = mesh.vertices;
    const MinimiserReport a = fit.minimiseGaussNewton(gn, tight);
    tight.maxIterations = 50000;
    Vertices lb = mesh.vertices;
    const MinimiserReport b = fit.minimiseLbfgs(lb, tight);
    QVERIFY2(std::abs(a.energy - b.energy) < 1e-6 * a.energy,
             qPrintable(QString("GN %1 (%2 it), L-BFGS %3 (%4 it)")
                            .arg(a.energy, 0, 'g', 12).arg(a.iterations)
                            .arg(b.energy, 0, 'g', 12).arg(b.iterations)));
    const double moved = (gn - mesh.vertices).rowwise().norm().maxCoeff();
    QVERIFY(moved > 0.5);
    QVERIFY2((gn - lb).rowwise().norm().maxCoeff() < 0.02 * moved, // the valley is flat
             qPrintable(QString::number((gn - lb).rowwise().norm().maxCoeff())));
    const MeasurementEnergy guarded(lins, goal, mesh.vertices);
    QVERIFY(guarded.terms().size() > energy.terms().size());
    const VertexFit withGuards(topology, smoothness, &solver, guarded, mesh.vertices, 0.1);
    Vertices gnGuarded = mesh.vertices, lbGuarded = mesh.vertices;
    tight.maxIterations = 200;
    const MinimiserReport c = withGuards.minimiseGaussNewton(gnGuarded, tight);
    tight.maxIterations = 50000;
    const MinimiserReport d = withGuards.minimiseLbfgs(lbGuarded, tight);
    QVERIFY2(std::abs(c.energy - d.energy) < 1e-5 * c.energy,
             qPrintable(QString("GN %1, L-BFGS %2").arg(c.energy, 0, 'g', 12)
                            .arg(d.energy, 0, 'g', 12)));
  }

  void gaussNewtonConvergesFurtherThanLbfgsOnALargerMesh() {
    // What the paper's solver leaves on the table at 100 iterations: the slow, smooth
    // relaxation of the surroundings. Gauss-Newton gets the lower energy in fewer iterations.
    const Problem p(3000);
    const MeasurementEnergy energy = p.energyAt(p.toy.mesh.vertices);
    const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.1);
    Vertices gn = p.toy.mesh.vertices, lb = p.toy.mesh.vertices;
    const MinimiserReport a = fit.minimiseGaussNewton(gn, {});
    const MinimiserReport b = fit.minimiseLbfgs(lb, {});
    QVERIFY(a.iterations < b.iterations);
    QVERIFY(a.energy < b.energy);
  }

  void withoutSmoothnessOnlyTouchedVerticesMove() {
    const Problem p(1000);
    const MeasurementEnergy energy = p.energyAt(p.toy.mesh.vertices);
    const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.0);
    Vertices x = p.toy.mesh.vertices;
    MinimiserReport r;
    try {
      r = fit.minimiseGaussNewton(x, {});
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    QVERIFY(r.iterations > 0);
    QVERIFY(r.energy < 1e-6 * fit.energy(p.toy.mesh.vertices));
    std::vector<bool> touched(std::size_t(x.rows()), false);
    for (const int v : energy.vertices())
      touched[std::size_t(v)] = true;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (!touched[std::size_t(i)]) QVERIFY((x.row(i) - p.toy.mesh.vertices.row(i)).norm() < 1e-9);
  }

  void observerAndCancellation() {
    const Problem p(1000);
    const MeasurementEnergy energy = p.energyAt(p.toy.mesh.vertices);
    const VertexFit fit(p.topology, p.smoothness, &p.solver, energy, p.toy.mesh.vertices, 0.1);
    for (const bool gaussNewton : {true, false}) {
      CancellationSource source;
      Vertices x = p.toy.mesh.vertices;
      int last = 0;
      const IterationObserver observer = [&](int i, const Eigen::VectorXd& at, double e) {
        QCOMPARE(at.size(), x.size());
        QVERIFY(std::isfinite(e));
        last = i;
        if (i == 2) source.cancel();
        source.token().throwIfCancelled();
      };
      if (gaussNewton)
        QVERIFY_THROWS_EXCEPTION(Cancelled, fit.minimiseGaussNewton(x, {}, observer, source.token()));
      else
        QVERIFY_THROWS_EXCEPTION(Cancelled, fit.minimiseLbfgs(x, {}, observer));
      QCOMPARE(last, 2);
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             VertexFit(p.topology, p.smoothness, &p.solver, energy,
                                       p.toy.mesh.vertices, 1.0));
  }
};

QTEST_APPLESS_MAIN(VertexFitTest)
#include "VertexFitTest.moc"
