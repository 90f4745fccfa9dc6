#include "core/fit/ShapeSpaceFit.h"

#include "FitTestSupport.h"
#include "core/measure/EnclosedVolume.h"
#include "core/model/ScaledBasis.h"
#include "core/model/ShapeSpace.h"

#include <Eigen/QR>

#include <QtTest>

using namespace mensura;

namespace {
// A shape space spanned exactly by three known linear modes (stretch, girth, a waist bulge)
// around the toy mesh, so a target made of those modes is reachable and unique.
struct KnownSpace {
  TriangleMesh base = bodySizedTestMesh(1500);
  std::vector<Vertices> modes;
  ShapeSpace space;
  KnownSpace() {
    Vertices stretch = Vertices::Zero(base.vertexCount(), 3), girth = stretch, bulge = stretch;
    for (int i = 0; i < base.vertexCount(); ++i) {
      const double x = base.vertices(i, 0), y = base.vertices(i, 1), z = base.vertices(i, 2);
      stretch(i, 1) = 0.05 * y;
      girth.row(i) << 0.05 * x, 0.0, 0.05 * z;
      const double b = 0.06 * std::exp(-std::pow((y - 1000.0) / 150.0, 2));
      bulge.row(i) << b * x, 0.0, b * z;
    }
    modes = {stretch, girth, bulge};
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    std::vector<Vertices> shapes;
    for (int s = 0; s < 12; ++s)
      shapes.push_back(shapeWith({normal(rng), normal(rng), normal(rng)}));
    std::vector<const Vertices*> p;
    for (const Vertices& v : shapes)
      p.push_back(&v);
    space = principalComponents(p).space;
  }
  Vertices shapeWith(const std::array<double, 3>& c) const {
    Vertices v = base.vertices;
    for (int m = 0; m < 3; ++m)
      v += c[std::size_t(m)] * modes[std::size_t(m)];
    return v;
  }
};

Vertices shapeOf(const ShapeSpace& space, const Eigen::VectorXd& z) {
  return shapeFromWeights(space, z.cwiseProduct(space.sd));
}

// Stature, waist and hip of the toy layout: three measurements that pin the three modes down.
MeasurementSet threeModeMeasurements() {
  MeasurementSet set = test::toyMeasurements(test::toyLayout(1500));
  std::erase_if(set.measurements, [](const MeasurementDefinition& m) {
    return m.name != "stature" && m.name != "waist" && m.name != "hip";
  });
  return set;
}

// E_m linearised at the mean shape, every toy measurement's target 2 % longer than there.
MeasurementEnergy twoPercentLongerAtTheMean(const KnownSpace& k) {
  const Measurer measurer(k.base.faces, test::toyMeasurements(test::toyLayout(1500)));
  const Vertices at = shapeOf(k.space, Eigen::VectorXd::Zero(k.space.sd.size()));
  std::vector<Linearisation> lins;
  std::vector<double> targets;
  for (int i = 0; i < measurer.count(); ++i) {
    lins.push_back(measurer.linearise(i, at));
    targets.push_back(lins.back().value * 1.02);
  }
  return MeasurementEnergy(lins, targets, at);
}
// Central differences of the fit's energy in z.
Eigen::VectorXd numericGradient(const ShapeSpaceFit& fit, const Eigen::VectorXd& z) {
  Eigen::VectorXd numeric(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    Eigen::VectorXd up = z, down = z;
    up(i) += 1e-6;
    down(i) -= 1e-6;
    numeric(i) = (fit.energy(up) - fit.energy(down)) / 2e-6;
  }
  return numeric;
}
} // namespace

class ShapeSpaceFitTest : public QObject {
  Q_OBJECT
private slots:
  void gradientAgreesWithFiniteDifferences() {
    const KnownSpace k;
    const MeasurementEnergy energy = twoPercentLongerAtTheMean(k);
    const ShapeSpaceFit fit(k.space, energy);
    Eigen::VectorXd z(k.space.sd.size());
    z << 0.3, -0.7, 0.2;
    Eigen::VectorXd analytic;
    fit.energy(z, analytic);
    const Eigen::VectorXd numeric = numericGradient(fit, z);
    QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-6,
             qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
    // positions() are the shape's rows at the touched vertices, to the float rounding of the
    // rows (1e-7 of the displacement from the mean, here tens of mm)
    const Vertices full = shapeOf(k.space, z);
    const double off = (fit.positions(z) - energy.gather(full)).cwiseAbs().maxCoeff();
    QVERIFY2(off < 1e-5, qPrintable(QString::number(off)));
  }

  void findsTheKnownShapeFromItsMeasurements() {
    const KnownSpace k;
    const MeasurementSet set = threeModeMeasurements();
    const Measurer measurer(k.base.faces, set);
    const Vertices target = k.shapeWith({1.0, -0.5, 0.8});
    const Eigen::VectorXd goal = measurer.measureAll(target);

    Eigen::VectorXd z = Eigen::VectorXd::Zero(k.space.sd.size()); // start at the mean
    TerminationCriteria criteria;
    criteria.maxIterations = 200;
    for (int r = 0; r < 5; ++r) { // relinearise, as the predictor does s times
      const Vertices at = shapeOf(k.space, z);
      std::vector<Linearisation> lins;
      for (int i = 0; i < measurer.count(); ++i)
        lins.push_back(measurer.linearise(i, at));
      const MeasurementEnergy energy(lins, {goal.data(), goal.data() + goal.size()}, at);
      ShapeSpaceFit(k.space, energy).minimise(z, criteria);
    }
    const Vertices found = shapeOf(k.space, z);
    const Eigen::VectorXd achieved = measurer.measureAll(found);
    QVERIFY2((achieved - goal).cwiseAbs().maxCoeff() < 0.05,
             qPrintable(QString::number((achieved - goal).cwiseAbs().maxCoeff())));
    QVERIFY2((found - target).rowwise().norm().maxCoeff() < 1.0,
             qPrintable(QString::number((found - target).rowwise().norm().maxCoeff())));
  }

  // Where every target is met the residuals vanish and the Gauss-Newton curvature is the exact
  // Hessian of E_m: compare it with central differences of the analytic gradient.
  void curvatureIsTheHessianWhereTheTargetsAreMet() {
    const KnownSpace k;
    const test::ToyLayout layout = test::toyLayout(1500);
    const Measurer measurer(k.base.faces, test::toyMeasurements(layout));
    Eigen::VectorXd z(k.space.sd.size());
    z << 0.3, -0.7, 0.2;
    const Vertices at = shapeOf(k.space, z);
    std::vector<Linearisation> lins;
    std::vector<double> targets;
    for (int i = 0; i < measurer.count(); ++i) {
      lins.push_back(measurer.linearise(i, at));
      targets.push_back(lins.back().value);
    }
    const MeasurementEnergy energy(lins, targets, at);
    const ShapeSpaceFit fit(k.space, energy);
    const Eigen::MatrixXd analytic = fit.curvature(z, 0.0);
    Eigen::MatrixXd numeric(z.size(), z.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      Eigen::VectorXd up = z, down = z, gUp, gDown;
      up(i) += 1e-5;
      down(i) -= 1e-5;
      fit.energy(up, gUp);
      fit.energy(down, gDown);
      numeric.col(i) = (gUp - gDown) / 2e-5;
    }
    const double difference = (analytic - numeric).norm() / numeric.norm();
    QVERIFY2(difference < 1e-6, qPrintable(QString::number(difference)));
    // the damping adds its share of the largest diagonal entry; the scaled basis agrees
    const ScaledBasis scaled = scaledBasis(k.space);
    const Eigen::MatrixXd fast = ShapeSpaceFit(k.space, scaled, energy).curvature(z, 0.0);
    QVERIFY((fast - analytic).norm() < 1e-5 * analytic.norm());
    const Eigen::MatrixXd damped = fit.curvature(z, 1e-3);
    QVERIFY(((damped - analytic) - 1e-3 * analytic.diagonal().maxCoeff() *
                                       Eigen::MatrixXd::Identity(z.size(), z.size()))
                .norm() < 1e-9 * analytic.norm());
  }

  // A stature (one residual ~ L^2) beside two circumferences (many residuals ~ (L/N)^2 each)
  // is badly conditioned; preconditioned, the paper's defaults (s = 3, 100 iterations) meet
  // the targets well inside the iteration cap.
  void meetsMixedTargetsWithinThePapersIterationCap() {
    const KnownSpace k;
    const MeasurementSet set = threeModeMeasurements();
    const Measurer measurer(k.base.faces, set);
    const Eigen::VectorXd goal = measurer.measureAll(k.shapeWith({-1.2, 0.9, -0.6}));
    Eigen::VectorXd z = Eigen::VectorXd::Zero(k.space.sd.size());
    int iterations = 0;
    for (int r = 0; r < 3; ++r) {
      const Vertices at = shapeOf(k.space, z);
      std::vector<Linearisation> lins;
      for (int i = 0; i < measurer.count(); ++i)
        lins.push_back(measurer.linearise(i, at));
      const MeasurementEnergy energy(lins, {goal.data(), goal.data() + goal.size()}, at);
      TerminationCriteria criteria;
      criteria.negligibleEnergy = energy.negligibleValue(criteria.relativeEnergyTolerance);
      const MinimiserReport report = ShapeSpaceFit(k.space, energy).minimise(z, criteria);
      QVERIFY2(report.iterations < criteria.maxIterations, qPrintable(QString::number(r)));
      iterations += report.iterations;
    }
    const double error = (measurer.measureAll(shapeOf(k.space, z)) - goal).cwiseAbs().maxCoeff();
    QVERIFY2(error < 0.05, qPrintable(QString::number(error)));
    QVERIFY2(iterations < 100, qPrintable(QString::number(iterations)));
  }

  // The row-major float basis gives the energies of the column-major double basis, to its
  // rounding.
  void theScaledBasisGivesTheSameEnergy() {
    const KnownSpace k;
    const MeasurementEnergy energy = twoPercentLongerAtTheMean(k);
    const ScaledBasis scaled = scaledBasis(k.space);
    const ShapeSpaceFit exact(k.space, energy), fast(k.space, scaled, energy);
    Eigen::VectorXd z(k.space.sd.size());
    z << 0.3, -0.7, 0.2;
    Eigen::VectorXd ge, gf;
    const double e = exact.energy(z, ge), f = fast.energy(z, gf);
    QVERIFY2(std::abs(e - f) < 1e-5 * e, qPrintable(QString("%1 vs %2").arg(e).arg(f)));
    QVERIFY(test::relativeDifference(ge, gf) < 1e-5);
    QVERIFY((exact.positions(z) - fast.positions(z)).cwiseAbs().maxCoeff() < 1e-3);
  }

  // Targets out of reach within |z| <= l: the bounded minimisation stays in the box and
  // ends below its start; minimising without the bound and clamping afterwards (the paper's
  // order) lands higher, here even above the start.
  void staysWithinTheBoundAndBelowItsStart() {
    const KnownSpace k;
    const MeasurementSet set = threeModeMeasurements();
    const Measurer measurer(k.base.faces, set);
    // The weights of this shape are several standard deviations out (sd ~ 1 here).
    const Eigen::VectorXd goal = measurer.measureAll(k.shapeWith({4.0, -3.0, 3.5}));
    const double l = 1.0;
    Eigen::VectorXd start = Eigen::VectorXd::Zero(k.space.sd.size());
    const Vertices at = shapeOf(k.space, start);
    std::vector<Linearisation> lins;
    for (int i = 0; i < measurer.count(); ++i)
      lins.push_back(measurer.linearise(i, at));
    const MeasurementEnergy energy(lins, {goal.data(), goal.data() + goal.size()}, at);
    const ShapeSpaceFit fit(k.space, energy);
    TerminationCriteria criteria;
    criteria.maxIterations = 200;
    Eigen::VectorXd bounded = start, free = start;
    fit.minimise(bounded, criteria, l);
    fit.minimise(free, criteria);
    QVERIFY(bounded.cwiseAbs().maxCoeff() <= l);
    QVERIFY(bounded.cwiseAbs().maxCoeff() > l - 1e-9); // the bound is active
    QVERIFY(free.cwiseAbs().maxCoeff() > l);
    const Eigen::VectorXd clamped = free.cwiseMax(-l).cwiseMin(l);
    QVERIFY(fit.energy(bounded) < fit.energy(start));
    QVERIFY2(fit.energy(bounded) < fit.energy(clamped),
             qPrintable(QString("%1 vs %2").arg(fit.energy(bounded)).arg(fit.energy(clamped))));
    // At the bounded minimum no free component can lower the energy: the projected gradient
    // vanishes relative to the gradient at the start.
    Eigen::VectorXd g, g0;
    fit.energy(bounded, g);
    fit.energy(start, g0);
    for (Eigen::Index i = 0; i < g.size(); ++i)
      if (std::abs(bounded(i)) < l || g(i) * bounded(i) > 0.0)
        QVERIFY2(std::abs(g(i)) < 1e-4 * g0.norm(), qPrintable(QString::number(g(i))));
  }

  // Stature, waist and a body mass pin the three modes as stature, waist and hip do: the mass
  // term (its volume linearised in z) against central differences and, at its linearisation,
  // the exact mass term; then the fit, relinearised as the predictor does.
  void findsTheKnownShapeFromStatureWaistAndMass() {
    const KnownSpace k;
    MeasurementSet set = threeModeMeasurements();
    std::erase_if(set.measurements, [](const MeasurementDefinition& m) { return m.name == "hip"; });
    const Measurer measurer(k.base.faces, set);
    const Vertices target = k.shapeWith({1.0, -0.5, 0.8});
    const Eigen::VectorXd goal = measurer.measureAll(target);
    const MassDefinition density{1010.0};
    const double kg = density.kilogramsPerCubicMillimetre() * enclosedVolume(k.base.faces, target);
    const MassEnergy mass(k.base.faces, density, kg, EnergyWeighting::PerMeasurement);
    const ScaledBasis scaled = scaledBasis(k.space);

    Eigen::VectorXd z = Eigen::VectorXd::Zero(k.space.sd.size());
    TerminationCriteria criteria;
    criteria.maxIterations = 200;
    for (int r = 0; r < 5; ++r) {
      const Vertices at = shapeOf(k.space, z);
      std::vector<Linearisation> lins;
      for (int i = 0; i < measurer.count(); ++i)
        lins.push_back(measurer.linearise(i, at));
      const MeasurementEnergy energy(lins, {goal.data(), goal.data() + goal.size()}, at,
                                     EnergyWeighting::PerMeasurement);
      const ShapeSpaceFit fit(k.space, scaled, energy, mass, z);
      if (r == 0) {
        Eigen::VectorXd at0(3), analytic;
        at0 << 0.3, -0.7, 0.2;
        fit.energy(at0, analytic);
        const Eigen::VectorXd numeric = numericGradient(fit, at0);
        QVERIFY2(test::relativeDifference(analytic, numeric) < 1e-5,
                 qPrintable(QString::number(test::relativeDifference(analytic, numeric))));
        // At its linearisation the mass term is the exact one.
        const ShapeSpaceFit without(k.space, scaled, energy);
        QVERIFY(std::abs(fit.energy(z) - without.energy(z) -
                         mass.value(shapeFromNormalised(k.space, scaled, z))) <
                1e-6 * fit.energy(z));
      }
      fit.minimise(z, criteria);
    }
    const Vertices found = shapeOf(k.space, z);
    QVERIFY2(std::abs(mass.massOf(found) / kg - 1.0) < 1e-4,
             qPrintable(QString::number(mass.massOf(found) / kg - 1.0)));
    QVERIFY2((found - target).rowwise().norm().maxCoeff() < 1.0,
             qPrintable(QString::number((found - target).rowwise().norm().maxCoeff())));
  }

  // A weight alone: no segments at all, only the mass term (Eigen's empty product once
  // crashed the predictor with a division by zero here).
  // With as many components as a real model (Eigen only blocks large products).
  void fitsAWeightAlone() {
    const KnownSpace k;
    ShapeSpace space = k.space;
    const Eigen::Index components = 64;
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd random(space.mean.size(), components);
    for (Eigen::Index i = 0; i < random.size(); ++i) random.data()[i] = normal(rng);
    random.leftCols(3) = k.space.basis;
    space.basis = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ() *
                  Eigen::MatrixXd::Identity(space.mean.size(), components);
    space.sd = Eigen::VectorXd::Constant(components, 20.0);
    const MassDefinition density{1000.0};
    const ScaledBasis scaled = scaledBasis(space);
    const double kg = 1.05 * density.kilogramsPerCubicMillimetre() *
                      enclosedVolume(k.base.faces, shapeOf(space, Eigen::VectorXd::Zero(components)));
    const MassEnergy mass(k.base.faces, density, kg, EnergyWeighting::PerMeasurement);
    const MeasurementEnergy none;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(components);
    for (int r = 0; r < 3; ++r) {
      TerminationCriteria criteria;
      criteria.maxIterations = 100;
      const ShapeSpaceFit fit(space, scaled, none, mass, z);
      fit.minimise(z, criteria);
    }
    QVERIFY2(std::abs(mass.massOf(shapeOf(space, z)) / kg - 1.0) < 1e-6,
             qPrintable(QString::number(mass.massOf(shapeOf(space, z)) / kg - 1.0)));
  }

  void nothingToFitIsANoOp() {
    const KnownSpace k;
    const MeasurementEnergy none;
    Eigen::VectorXd z = Eigen::VectorXd::Constant(k.space.sd.size(), 0.5);
    const MinimiserReport r = ShapeSpaceFit(k.space, none).minimise(z, {});
    QCOMPARE(r.iterations, 0);
    QCOMPARE(z(0), 0.5);
  }
};

QTEST_APPLESS_MAIN(ShapeSpaceFitTest)
#include "ShapeSpaceFitTest.moc"
