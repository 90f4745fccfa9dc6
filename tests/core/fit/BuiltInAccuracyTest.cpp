// Issue 4's accuracy criterion on the built-in population (PredictorTest checks it on a toy one):
// held-out subjects, measured digitally, predicted by a model trained on the others with all
// their measurements given. The full pipeline's Euclidean, geodesic and height errors must be
// within 0.05 mm, its circumferences (plane-slice and composite) within 2 mm, and it must
// never be worse than feature analysis alone. `mensura-cli bench --suite pipeline --set DIR`
// gives the figures on 20 of 220 medium subjects; this is the small low-resolution version.
#include "core/fit/Predictor.h"
#include "core/measure/Measurer.h"
#include "core/model/Training.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

class BuiltInAccuracyTest : public QObject {
  Q_OBJECT

private slots:
  void fullPipelineMeetsTheCriterionOnHeldOutSubjects() {
    synth::SyntheticOptions options;
    options.subjects = 45;
    options.seed = 1;
    options.resolution = synth::Resolution::Low;
    TrainingSet set = synth::generateSyntheticPopulation(options);
    const int heldOut = 5;
    std::vector<Vertices> test;
    for (int i = 0; i < heldOut; ++i)
      test.push_back(set.subjects[std::size_t(i)].vertices);
    set.subjects.erase(set.subjects.begin(), set.subjects.begin() + heldOut);
    const auto model = std::make_shared<const Model>(trainModel(set));
    const Predictor predictor(model);
    const Measurer measurer(model->faces, model->measurementSet);
    for (int s = 0; s < heldOut; ++s) {
      const Eigen::VectorXd values = measurer.measureAll(test[std::size_t(s)]);
      Targets targets;
      for (Eigen::Index i = 0; i < values.size(); ++i)
        targets.push_back(values(i));
      const PredictionResult r = predictor.predict(targets);
      for (int i = 0; i < model->measurementCount(); ++i) {
        const MeasurementOutcome& o = r.measurements[std::size_t(i)];
        const MeasurementDefinition& m = model->measurementSet.measurements[std::size_t(i)];
        const bool girth =
            m.kind() == MeasurementKind::Circumference || m.kind() == MeasurementKind::Composite;
        const double error = std::abs(o.error()),
                     faError = std::abs(o.afterFeatureAnalysis - o.target);
        const QString what = QString("subject %1 %2: full %3, fa %4 (mm, or kg for a mass)")
                                 .arg(s)
                                 .arg(QString::fromStdString(m.name))
                                 .arg(error)
                                 .arg(faError);
        // A weight to 0.1 % (0.07 kg at 70 kg, below a scale's 0.1 kg): stage 2 weighs it as
        // a girth, not as one stiff segment (Predictor.cpp, kStage2MassStiffness).
        const double limit = m.isMass() ? 1e-3 * o.target : girth ? 2.0 : 0.05;
        QVERIFY2(error <= limit, qPrintable(what));
        // Never worse per measurement, up to 0.01 mm: feature analysis may land within a few
        // micrometres of one target by chance, below what the refinement stages resolve.
        QVERIFY2(error <= faError + 0.01, qPrintable(what));
      }
      QVERIFY(r.stage2.misfit <= r.featureAnalysis.misfit);
    }
  }
};

QTEST_APPLESS_MAIN(BuiltInAccuracyTest)
#include "BuiltInAccuracyTest.moc"
