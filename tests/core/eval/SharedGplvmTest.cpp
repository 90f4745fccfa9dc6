// The shared GPLVM against known answers: its likelihood gradient against finite differences
// (training and prediction objectives), and a toy problem where both views are smooth maps of a
// 1-D latent t, so that one view determines the other; the prediction must recover it.
#include "core/eval/SharedGplvm.h"

#include "core/population/makehuman/Random.h"

#include <QtTest>

#include <cmath>

using namespace mensura;
using namespace mensura::eval;

namespace {

// View A: 3 measurements-like columns of t (different units); view B: 5 "PCA weights" of t.
Eigen::VectorXd viewA(double t) {
  return Eigen::Vector3d(1700.0 + 80.0 * t, 900.0 + 60.0 * std::sin(1.5 * t), 400.0 + 20.0 * t * t);
}
Eigen::VectorXd viewB(double t) {
  Eigen::VectorXd b(5);
  b << 50.0 * t, 30.0 * std::cos(2.0 * t), 10.0 * t * t - 5.0, 4.0 * std::sin(3.0 * t), 1.0 * t;
  return b;
}

struct Toy {
  std::vector<GplvmView> views;
  std::vector<double> t;
};

Toy toy(int n, double noise, std::uint64_t seed) {
  makehuman::Random random(seed);
  Toy toy;
  Eigen::MatrixXd a(n, 3), b(n, 5);
  for (int i = 0; i < n; ++i) {
    const double t = -1.5 + 3.0 * (i + 0.5) / n;
    toy.t.push_back(t);
    a.row(i) = viewA(t).transpose();
    b.row(i) = viewB(t).transpose();
    for (int j = 0; j < 3; ++j)
      a(i, j) += noise * random.normal();
  }
  toy.views = {{a, GplvmView::Scaling::PerColumn}, {b, GplvmView::Scaling::Whole}};
  return toy;
}

// Central differences of f along every coordinate.
template <typename F> Eigen::VectorXd numericGradient(const F& f, const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd p = x, m = x;
    p(i) += h;
    m(i) -= h;
    g(i) = (f(p) - f(m)) / (2.0 * h);
  }
  return g;
}

} // namespace

class SharedGplvmTest : public QObject {
  Q_OBJECT
private slots:
  void likelihoodGradientMatchesFiniteDifferences() {
    const Toy t = toy(12, 0.5, 7);
    SharedGplvmOptions options;
    options.latentDimensions = 2;
    options.trainingIterations = 0; // the start point: PCA latents, initial kernels
    const SharedGplvm model(t.views, options);
    // Away from the start as well: perturb every parameter.
    makehuman::Random random(3);
    Eigen::VectorXd p = model.packedParameters();
    for (Eigen::Index i = 0; i < p.size(); ++i)
      p(i) += 0.2 * random.normal();
    Eigen::VectorXd analytic;
    model.negativeLogLikelihood(p, &analytic);
    const Eigen::VectorXd numeric =
        numericGradient([&](const Eigen::VectorXd& x) { return model.negativeLogLikelihood(x, nullptr); },
                        p, 1e-6);
    QVERIFY2((analytic - numeric).norm() <= 1e-5 * std::max(1.0, numeric.norm()),
             qPrintable(QString("analytic %1 numeric %2 difference %3")
                            .arg(analytic.norm())
                            .arg(numeric.norm())
                            .arg((analytic - numeric).norm())));
  }

  void latentObjectiveGradientMatchesFiniteDifferences() {
    const Toy t = toy(20, 0.5, 8);
    SharedGplvmOptions options;
    options.latentDimensions = 2;
    options.trainingIterations = 50;
    const SharedGplvm model(t.views, options);
    const Eigen::VectorXd y = model.scaled(0, viewA(0.3));
    for (const std::vector<int>& columns : {std::vector<int>{0, 1, 2}, std::vector<int>{1}}) {
      const Eigen::VectorXd x = Eigen::Vector2d(0.4, -0.7);
      Eigen::VectorXd analytic;
      model.latentObjective(0, y, columns, x, &analytic);
      const Eigen::VectorXd numeric = numericGradient(
          [&](const Eigen::VectorXd& at) { return model.latentObjective(0, y, columns, at, nullptr); },
          x, 1e-4); // the learnt noise is small, so the objective is steep: a wider step
      QVERIFY2((analytic - numeric).norm() <= 1e-4 * std::max(1.0, numeric.norm()),
               qPrintable(QString("difference %1").arg((analytic - numeric).norm())));
    }
  }

  void trainingLowersTheLikelihood() {
    const Toy t = toy(40, 0.5, 9);
    SharedGplvmOptions start;
    start.latentDimensions = 2;
    start.trainingIterations = 0;
    SharedGplvmOptions trained = start;
    trained.trainingIterations = 300;
    const double before = SharedGplvm(t.views, start).trainingNegativeLogLikelihood();
    const SharedGplvm model(t.views, trained);
    QVERIFY2(model.trainingNegativeLogLikelihood() < before - 10.0,
             qPrintable(QString("%1 -> %2").arg(before).arg(model.trainingNegativeLogLikelihood())));
    for (int v = 0; v < 2; ++v) {
      // The views are nearly noise-free functions of the latent: little white noise is learnt.
      QVERIFY(model.kernel(v).noise() < 0.05);
    }
  }

  void predictsTheOtherViewOfTheToyProblem() {
    // 30 points: with 16 the optimiser tore the last point away from its neighbours in latent
    // space (a gap the prediction fell into); the curve needs denser samples than that.
    const Toy t = toy(30, 0.0, 10);
    SharedGplvmOptions options;
    options.latentDimensions = 2;
    options.trainingIterations = 400;
    const SharedGplvm model(t.views, options);
    double worst = 0.0, nearestWorst = 0.0, scale = 0.0;
    for (const double s : {-1.2, -0.55, 0.05, 0.61, 1.33}) { // between the training points
      const Eigen::VectorXd b = model.predict(0, viewA(s), std::vector<bool>(3, true), 1);
      worst = std::max(worst, (b - viewB(s)).norm());
      scale = std::max(scale, viewB(s).norm());
      double nearest = 1e300; // the training point nearest in t: what a lookup would give
      for (const double ti : t.t)
        nearest = std::min(nearest, (viewB(ti) - viewB(s)).norm() + 1e-9 * std::abs(ti - s));
      nearestWorst = std::max(nearestWorst, nearest);
    }
    qInfo("worst error %.3f, nearest training point %.3f, view size %.1f", worst, nearestWorst,
          scale);
    // The GP interpolates between the training points: well below a lookup's error.
    QVERIFY2(worst < 0.25 * nearestWorst && worst < 0.01 * scale,
             qPrintable(QString("worst %1, nearest %2, of %3").arg(worst).arg(nearestWorst).arg(scale)));
  }

  void predictsFromAPartialObservation() {
    const Toy t = toy(40, 0.0, 11);
    SharedGplvmOptions options;
    options.latentDimensions = 2;
    options.trainingIterations = 400;
    const SharedGplvm model(t.views, options);
    // Column 0 alone (linear in t) determines t.
    const double s = 0.83;
    Eigen::VectorXd a = viewA(s);
    a(1) = a(2) = 0.0; // ignored
    const Eigen::VectorXd b = model.predict(0, a, {true, false, false}, 1);
    QVERIFY2((b - viewB(s)).norm() < 0.05 * viewB(s).norm(),
             qPrintable(QString("error %1").arg((b - viewB(s)).norm())));
    // The mean of the given view at the found latent reproduces the given column.
    const Eigen::VectorXd x = model.latentFor(0, a, {true, false, false});
    QVERIFY(std::abs(model.meanAt(0, x)(0) - viewA(s)(0)) < 2.0); // of a 240 mm range
  }

  void rejectsBadInput() {
    const Toy t = toy(10, 0.1, 12);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SharedGplvm({}, {}));
    std::vector<GplvmView> mismatched = t.views;
    mismatched[1].data.conservativeResize(9, 5);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SharedGplvm(mismatched, {}));
    std::vector<GplvmView> nan = t.views;
    nan[0].data(3, 1) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SharedGplvm(nan, {}));
    SharedGplvmOptions tooMany;
    tooMany.latentDimensions = 10;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SharedGplvm(t.views, tooMany));
    SharedGplvmOptions quick;
    quick.latentDimensions = 1;
    quick.trainingIterations = 5;
    const SharedGplvm model(t.views, quick);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             model.latentFor(0, viewA(0.0), std::vector<bool>(3, false)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             model.latentFor(0, viewA(0.0), std::vector<bool>(2, true)));
  }
};

QTEST_APPLESS_MAIN(SharedGplvmTest)
#include "SharedGplvmTest.moc"
