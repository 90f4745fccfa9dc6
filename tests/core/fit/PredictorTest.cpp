#include "core/fit/Predictor.h"

#include "FitTestSupport.h"
#include "core/model/MeasurementInference.h"
#include "core/model/Plausibility.h"
#include "core/model/ScaledBasis.h"
#include "core/measure/Measurer.h"
#include "core/model/ShapeSpace.h"
#include "core/model/Training.h"

#include <QtTest>

#include <thread>

using namespace mensura;

namespace {
Targets all(const Eigen::VectorXd& v) {
  Targets t;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    t.push_back(v(i));
  return t;
}

bool sameResult(const PredictionResult& a, const PredictionResult& b) {
  if (a.vertices != b.vertices || a.stage1Vertices != b.stage1Vertices ||
      a.featureAnalysisVertices != b.featureAnalysisVertices || a.mahalanobis != b.mahalanobis ||
      a.measurements.size() != b.measurements.size())
    return false;
  for (std::size_t i = 0; i < a.measurements.size(); ++i)
    if (a.measurements[i].achieved != b.measurements[i].achieved ||
        a.measurements[i].target != b.measurements[i].target)
      return false;
  return true;
}
} // namespace

class PredictorTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const Model> model_;
  std::unique_ptr<Predictor> predictor_;
  std::vector<Vertices> heldOut_;
  std::vector<Eigen::VectorXd> heldOutValues_;

private slots:
  void initTestCase() {
    TrainingSet set = test::toyTrainingSet(34, 1500, 21);
    for (int i = 0; i < 4; ++i) { // hold four subjects out
      heldOut_.push_back(set.subjects.back().vertices);
      set.subjects.pop_back();
    }
    model_ = std::make_shared<const Model>(trainModel(set));
    predictor_ = std::make_unique<Predictor>(model_);
    const Measurer measurer(model_->faces, model_->measurementSet);
    for (const Vertices& v : heldOut_)
      heldOutValues_.push_back(measurer.measureAll(v));
  }

  void fullPipelineReachesHeldOutMeasurements() {
    for (std::size_t s = 0; s < heldOut_.size(); ++s) {
      const PredictionResult r = predictor_->predict(all(heldOutValues_[s]));
      double faTotal = 0.0, finalTotal = 0.0;
      for (int i = 0; i < model_->measurementCount(); ++i) {
        const MeasurementOutcome& o = r.measurements[std::size_t(i)];
        const MeasurementDefinition& m = model_->measurementSet.measurements[std::size_t(i)];
        QVERIFY(!o.inferred);
        QCOMPARE(o.target, heldOutValues_[s](i));
        const double tolerance =
            m.kind() == MeasurementKind::Circumference || m.kind() == MeasurementKind::Composite
                ? 2.0
                : 0.05;
        QVERIFY2(std::abs(o.error()) < tolerance,
                 qPrintable(QString::fromStdString(m.name) + ": " + QString::number(o.error())));
        faTotal += std::abs(o.afterFeatureAnalysis - o.target);
        finalTotal += std::abs(o.error());
      }
      QVERIFY(finalTotal <= faTotal); // never worse than feature analysis alone
      QVERIFY(r.stage1.iterations > 0 && r.stage2.iterations > 0);
      QVERIFY(r.mahalanobis > 0.0 && std::isfinite(r.mahalanobis));
      QCOMPARE(r.vertices.rows(), Eigen::Index(model_->vertexCount()));
    }
  }

  // Each stage is kept only if it fits the given targets at least as well (sum of squared
  // errors) as the one before, for every held-out subject and subset of targets,
  // also in the paper's order (minimise, then clamp), which a small l makes undo stage 1.
  void neverWorseThanFeatureAnalysis() {
    int rejected = 0;
    for (const bool withinBounds : {true, false})
      for (const double l : {3.0, 0.3})
        for (std::size_t s = 0; s < heldOut_.size(); ++s)
          for (const int given : {2, 5, model_->measurementCount()}) {
            Targets t(std::size_t(model_->measurementCount()));
            for (int i = 0; i < given; ++i)
              t[std::size_t(i)] = heldOutValues_[s](i);
            PredictionParameters p;
            p.l = l;
            p.stage1WithinBounds = withinBounds;
            const PredictionResult r = predictor_->predict(t, p);
            double faMisfit = 0.0, stage1Misfit = 0.0, finalMisfit = 0.0;
            for (int i = 0; i < given; ++i) {
              const MeasurementOutcome& o = r.measurements[std::size_t(i)];
              faMisfit += std::pow(o.afterFeatureAnalysis - o.target, 2);
              stage1Misfit += std::pow(o.afterStage1 - o.target, 2);
              finalMisfit += std::pow(o.error(), 2);
            }
            QVERIFY(std::abs(r.featureAnalysis.misfit - faMisfit) <= 1e-9 * (1.0 + faMisfit));
            QVERIFY(std::abs(r.stage1.misfit - stage1Misfit) <= 1e-9 * (1.0 + stage1Misfit));
            QVERIFY(std::abs(r.stage2.misfit - finalMisfit) <= 1e-9 * (1.0 + finalMisfit));
            QVERIFY(stage1Misfit <= faMisfit);
            QVERIFY(finalMisfit <= stage1Misfit);
            if (r.stage1.rejected) {
              ++rejected;
              QVERIFY(r.stage1Vertices == r.featureAnalysisVertices);
            }
            if (r.stage2.rejected) QVERIFY(r.vertices == r.stage1Vertices);
            // Within the bounds stage 1 stays inside |z| <= l (up to the basis' float rounding).
            const Eigen::VectorXd z =
                weightsOfShape(model_->shapeSpace, r.stage1Vertices).cwiseQuotient(model_->shapeSpace.sd);
            QVERIFY2(z.cwiseAbs().maxCoeff() <= l * (1.0 + 1e-4),
                     qPrintable(QString::number(z.cwiseAbs().maxCoeff())));
          }
    QVERIFY(rejected > 0); // the guard was exercised: the paper's clamp at l = 0.3 undoes stage 1
  }

  void methodsStopAfterTheirStage() {
    const Targets t = all(heldOutValues_[0]);
    PredictionParameters p;
    p.method = Method::FeatureAnalysis;
    const PredictionResult fa = predictor_->predict(t, p);
    QVERIFY(fa.vertices == fa.featureAnalysisVertices && fa.stage1Vertices == fa.vertices);
    QCOMPARE(fa.stage1.iterations, 0);
    for (const MeasurementOutcome& o : fa.measurements)
      QVERIFY(o.achieved == o.afterFeatureAnalysis && o.afterStage1 == o.afterFeatureAnalysis);
    p.method = Method::Pca;
    const PredictionResult pca = predictor_->predict(t, p);
    QVERIFY(pca.vertices == pca.stage1Vertices && pca.vertices != pca.featureAnalysisVertices);
    QCOMPARE(pca.stage2.iterations, 0);
    for (const MeasurementOutcome& o : pca.measurements)
      QVERIFY(o.achieved == o.afterStage1);
    QVERIFY(fa.featureAnalysisVertices == pca.featureAnalysisVertices);
    // The one-stage call gives the same body, without the rest of a prediction.
    QVERIFY(predictor_->featureAnalysis(t) == fa.vertices);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->featureAnalysis(Targets(2)));
  }

  void bothStage2SolversReachTheTargets() {
    PredictionParameters p;
    p.stage2Solver = Stage2Solver::Lbfgs;
    const PredictionResult lb = predictor_->predict(all(heldOutValues_[1]), p);
    const PredictionResult gn = predictor_->predict(all(heldOutValues_[1]));
    for (std::size_t i = 0; i < gn.measurements.size(); ++i) {
      QVERIFY(std::abs(lb.measurements[i].error()) < 2.0);
      QVERIFY(std::abs(gn.measurements[i].achieved - lb.measurements[i].achieved) < 2.0);
    }
    QVERIFY(gn.stage2.finalEnergy <= lb.stage2.finalEnergy * 1.0001);
  }

  // Stage 2 may leave the shape space, but must not make the body less human than its start:
  // with targets far beyond the population and almost no smoothing, every check the final body
  // fails, its stage-1 shape failed too. The guard raised lambda or kept stage 1 to get there.
  void stage2NeverMakesTheBodyImplausible() {
    const ScaledBasis basis = scaledBasis(model_->shapeSpace);
    const PlausibilityJudge judge(*model_, basis);
    const Measurer measurer(model_->faces, model_->measurementSet);
    const auto assess = [&](const Vertices& v) {
      Eigen::VectorXd values(model_->measurementCount());
      std::vector<MeasurementDefect> defects;
      for (int i = 0; i < model_->measurementCount(); ++i) {
        const Linearisation l = measurer.linearise(i, v);
        values(i) = l.value;
        defects.push_back(l.defect);
      }
      return judge.assess(v, values, defects);
    };
    int guarded = 0;
    for (int i = 0; i < model_->measurementCount(); ++i)
      for (const double factor : {0.55, 1.8}) {
        Targets t(std::size_t(model_->measurementCount()));
        t[std::size_t(i)] = factor * model_->measurementStatistics.mean(i);
        PredictionParameters p;
        p.lambda = 0.01;
        const PredictionResult r = predictor_->predict(t, p);
        const Plausibility start = assess(r.stage1Vertices);
        for (const PlausibilityCheck& c : r.plausibility.checks) {
          if (c.passed) continue;
          const auto before = std::find_if(start.checks.begin(), start.checks.end(),
                                           [&](const PlausibilityCheck& s) { return s.name == c.name; });
          QVERIFY2(before != start.checks.end() && !before->passed,
                   qPrintable(QString::fromStdString(model_->measurementSet.measurements[std::size_t(i)].name +
                                                     ": stage 2 broke " + c.name + " (" + c.detail + ")")));
        }
        QCOMPARE(r.plausibility.plausible(), assess(r.vertices).plausible());
        if (r.stage2.lambda > p.lambda || r.stage2.rejectedBecause.find("implausible") != std::string::npos) {
          ++guarded;
          QVERIFY(!r.stage2.retriedBecause.empty());
          // The paper's stage 2 (unguarded) keeps the body the guard refused: it fails a check
          // that its start passes.
          p.stage2Guard = false;
          const PredictionResult paper = predictor_->predict(t, p);
          QCOMPARE(paper.stage2.lambda, 0.01);
          QVERIFY(paper.stage2.retriedBecause.empty());
          bool broke = false;
          for (const PlausibilityCheck& c : paper.plausibility.checks)
            for (const PlausibilityCheck& b : start.checks)
              broke = broke || (c.name == b.name && !c.passed && b.passed);
          QVERIFY(broke);
        }
      }
    QVERIFY2(guarded > 0, "no target made stage 2 implausible: the guard was not exercised");
  }

  void unsetMeasurementsAreInferred() {
    Targets t(std::size_t(model_->measurementCount()));
    t[0] = heldOutValues_[2](0); // stature
    t[4] = heldOutValues_[2](4); // waist
    const PredictionResult r = predictor_->predict(t);
    const InferredMeasurements expected = inferMeasurements(model_->measurementStatistics, t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      QCOMPARE(r.measurements[i].inferred, !t[i].has_value());
      QCOMPARE(r.measurements[i].target, expected.values(Eigen::Index(i)));
    }
    QVERIFY(std::abs(r.measurements[0].error()) < 0.05);
    QVERIFY(std::abs(r.measurements[4].error()) < 2.0);
  }

  void noTargetsGiveTheFeatureAnalysisShape() {
    const PredictionResult r = predictor_->predict(Targets(std::size_t(model_->measurementCount())));
    QVERIFY(r.vertices == r.featureAnalysisVertices);
    for (std::size_t i = 0; i < r.measurements.size(); ++i)
      QCOMPARE(r.measurements[i].target, model_->measurementStatistics.mean(Eigen::Index(i)));
  }

  void refusesBadTargetsAndParameters() {
    const Targets good = all(heldOutValues_[0]);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(Targets(2)));
    Targets bad = good;
    bad[1] = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(bad));
    bad[1] = -3.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(bad));
    PredictionParameters p;
    p.lambda = 1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(good, p));
    p = {};
    p.s = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(good, p));
    p = {};
    p.l = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor_->predict(good, p));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Predictor(nullptr));
  }

  void reportsProgressAfterEachStageAndIteration() {
    std::vector<Progress> seen;
    PredictionParameters p;
    p.s = 2;
    const PredictionResult r =
        predictor_->predict(all(heldOutValues_[0]), p, [&](const Progress& x) { seen.push_back(x); });
    QVERIFY(!seen.empty());
    QCOMPARE(seen.front().stage, Stage::FeatureAnalysis);
    QVERIFY(seen.front().stageFinished);
    QVERIFY(*seen.front().vertices == r.featureAnalysisVertices);
    int finished = 0, stage1 = 0, stage2 = 0;
    for (std::size_t i = 1; i < seen.size(); ++i) {
      const Progress& x = seen[i];
      QVERIFY(x.vertices && x.vertices->rows() == model_->vertexCount());
      QVERIFY(int(x.stage) >= int(seen[i - 1].stage)); // stages in order
      if (x.stageFinished) {
        ++finished;
        continue;
      }
      QVERIFY(x.relinearisation >= 0 && x.relinearisation < p.s);
      (x.stage == Stage::Stage1 ? stage1 : stage2)++;
      if (seen[i - 1].stage == x.stage && !seen[i - 1].stageFinished &&
          seen[i - 1].relinearisation == x.relinearisation)
        QCOMPARE(x.iteration, seen[i - 1].iteration + 1); // one report per iteration
    }
    QCOMPARE(finished, 2);
    QCOMPARE(stage1, r.stage1.iterations);
    QCOMPARE(stage2, r.stage2.iterations);
    QVERIFY(seen.back().stage == Stage::Stage2 && seen.back().stageFinished);
    QVERIFY(*seen.back().vertices == r.vertices);
  }

  void cancellationStopsWithinOneIteration() {
    for (const Stage stage : {Stage::Stage1, Stage::Stage2})
      for (const Stage2Solver solver : {Stage2Solver::GaussNewton, Stage2Solver::Lbfgs}) {
        CancellationSource source;
        PredictionParameters p;
        p.stage2Solver = solver;
        p.l = 0.5; // the clamp after stage 1 leaves stage 2 work for more than two iterations
        bool cancelled = false, reportedAfter = false;
        QVERIFY_THROWS_EXCEPTION(Cancelled, predictor_->predict(all(heldOutValues_[3]), p,
                                                                [&](const Progress& x) {
                                                                  if (cancelled) reportedAfter = true;
                                                                  if (x.stage == stage && x.iteration == 2) {
                                                                    source.cancel();
                                                                    cancelled = true;
                                                                  }
                                                                },
                                                                source.token()));
        QVERIFY(cancelled);
        QVERIFY(!reportedAfter);
      }
    CancellationSource early;
    early.cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled,
                             predictor_->predict(all(heldOutValues_[3]), {}, {}, early.token()));
  }

  void isDeterministic() {
    const Targets t = all(heldOutValues_[1]);
    QVERIFY(sameResult(predictor_->predict(t), predictor_->predict(t)));
    QVERIFY(sameResult(predictOnce(model_, t), predictor_->predict(t)));
  }

  void threadsShareOnePredictor() {
    const Targets a = all(heldOutValues_[0]), b = all(heldOutValues_[2]);
    const PredictionResult serialA = predictor_->predict(a), serialB = predictor_->predict(b);
    PredictionResult parallelA, parallelB;
    {
      std::jthread ta([&] { parallelA = predictor_->predict(a); });
      std::jthread tb([&] { parallelB = predictor_->predict(b); });
    }
    QVERIFY(sameResult(serialA, parallelA));
    QVERIFY(sameResult(serialB, parallelB));
  }
};

QTEST_APPLESS_MAIN(PredictorTest)
#include "PredictorTest.moc"
