// The outside_shape_space rule on a toy population with a known shape space: a training body
// and the mean are inside; a body with one leading weight past l is outside for that l and
// inside for a larger one; a body with noise on every vertex is too rough; and a change along
// the trailing components (what stage 2's local corrections look like to the PCA) is not
// counted as leaving the shape space.
#include "core/eval/ShapeSpaceCheck.h"

#include "core/model/ShapeSpace.h"
#include "core/model/Training.h"
#include "tests/core/model/ToyPopulation.h"

#include <QtTest>

#include <random>

using namespace mensura;
using namespace mensura::eval;

class ShapeSpaceCheckTest : public QObject {
  Q_OBJECT
  TrainingSet set_ = test::toyTrainingSet(30, 1500, 4);
  Model model_ = trainModel(set_);

private slots:
  void componentsCarryingCountsTheLeadingVariance() {
    const Eigen::Vector4d sd(3.0, 2.0, 1.0, 0.1); // variances 9, 4, 1, 0.01 of 14.01
    QCOMPARE(componentsCarrying(sd, 0.5), 1);
    QCOMPARE(componentsCarrying(sd, 13.0 / 14.01), 2);
    QCOMPARE(componentsCarrying(sd, 0.999), 3); // 14 / 14.01 = 0.99929
    QCOMPARE(componentsCarrying(sd, 0.9995), 4);
    QCOMPARE(componentsCarrying(sd, 0.99), 3);
    QCOMPARE(componentsCarrying(sd, 1.0), 4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, componentsCarrying(sd, 0.0));
  }

  void trainingBodiesAndTheMeanAreInside() {
    const ShapeSpaceCheck check(model_);
    QVERIFY(check.checkedComponents() >= 1 && check.checkedComponents() <= model_.componentCount());
    const ShapeSpaceVerdict mean = check.check(
        shapeFromWeights(model_.shapeSpace, Eigen::VectorXd::Zero(model_.componentCount())), 3.0);
    QVERIFY(!mean.outside());
    QVERIFY(mean.largestWeight < 1e-6);
    for (const TrainingSubject& s : set_.subjects) {
      const ShapeSpaceVerdict v = check.check(s.vertices, 10.0);
      QVERIFY2(!v.outside(), qPrintable(QString("%1: weight %2, roughness %3 of %4")
                                            .arg(s.id.c_str()).arg(v.largestWeight)
                                            .arg(v.roughness).arg(check.roughnessLimit())));
    }
  }

  void aLeadingWeightPastLIsOutside() {
    const ShapeSpaceCheck check(model_);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(model_.componentCount());
    w(0) = 3.5 * model_.shapeSpace.sd(0);
    const Vertices body = shapeFromWeights(model_.shapeSpace, w);
    const ShapeSpaceVerdict v3 = check.check(body, 3.0), v4 = check.check(body, 4.0);
    QVERIFY(std::abs(v3.largestWeight - 3.5) < 1e-6);
    QVERIFY(v3.pastL && v3.outside());
    QVERIFY(!v4.pastL);
    // Exactly at the clamp is inside (feature analysis and stage 1 put weights there).
    w(0) = 3.0 * model_.shapeSpace.sd(0);
    QVERIFY(!check.check(shapeFromWeights(model_.shapeSpace, w), 3.0).pastL);
    // So is a weight at the clamp rebuilt through a float basis (rounding ~1e-7 relative):
    // counted as past l, it made 88 % of feature analysis's S_meas bodies "outside".
    w(0) = 3.0 * (1.0 + 1e-6) * model_.shapeSpace.sd(0);
    QVERIFY(!check.check(shapeFromWeights(model_.shapeSpace, w), 3.0).pastL);
    w(0) = 3.0 * 1.001 * model_.shapeSpace.sd(0);
    QVERIFY(check.check(shapeFromWeights(model_.shapeSpace, w), 3.0).pastL);
  }

  void aRoughBodyIsOutside() {
    const ShapeSpaceCheck check(model_);
    Vertices body = set_.subjects[0].vertices;
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 5.0); // 5 mm bumps on every vertex
    for (Eigen::Index i = 0; i < body.rows(); ++i)
      for (int c = 0; c < 3; ++c)
        body(i, c) += noise(rng);
    const ShapeSpaceVerdict v = check.check(body, 1e6);
    QVERIFY2(v.tooRough && v.outside(),
             qPrintable(QString("%1 of %2").arg(v.roughness).arg(check.roughnessLimit())));
    // With a generous factor the same body passes.
    const ShapeSpaceCheck lenient(model_, 1e6);
    QVERIFY(!lenient.check(body, 1e6).tooRough);
  }

  void trailingComponentsDoNotCount() {
    const ShapeSpaceCheck check(model_, 1.2, 0.9);
    const int k = model_.componentCount();
    QVERIFY2(check.checkedComponents() < k, "the toy model needs components past 90%");
    Eigen::VectorXd w = Eigen::VectorXd::Zero(k);
    w(k - 1) = 50.0 * model_.shapeSpace.sd(k - 1);
    const ShapeSpaceVerdict v = check.check(shapeFromWeights(model_.shapeSpace, w), 3.0);
    QVERIFY(!v.pastL);
    const ShapeSpaceCheck all(model_, 1.2, 1.0);
    QCOMPARE(all.checkedComponents(), k);
    QVERIFY(all.check(shapeFromWeights(model_.shapeSpace, w), 3.0).pastL);
  }
};

QTEST_APPLESS_MAIN(ShapeSpaceCheckTest)
#include "ShapeSpaceCheckTest.moc"
