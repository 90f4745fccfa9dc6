// Paper §5.3's small-training-set experiment on the toy population: it trains on the most
// typical subjects of the chosen sex and predicts the least typical ones, by the Mahalanobis
// ranking of their measurements (recomputed here), keeps each method's body and its distance
// to the true surface, and refuses sets without "sex" or with too few subjects by name.
#include "core/eval/SmallTrainingSet.h"

#include "core/common/InputError.h"
#include "core/eval/MeasurementGaussian.h"
#include "core/measure/Measurer.h"
#include "core/model/MeasurementInference.h"
#include "tests/core/model/ToyPopulation.h"

#include <QtTest>

#include <algorithm>

using namespace mensura;
using namespace mensura::eval;

namespace {
TrainingSet sexedToySet() {
  TrainingSet set = test::toyTrainingSet(24, 1500);
  for (std::size_t i = 0; i < set.subjects.size(); ++i)
    set.subjects[i].metadata["sex"] = i % 3 == 0 ? "male" : "female"; // 16 women, 8 men
  return set;
}

SmallSetOptions quick() {
  SmallSetOptions o;
  o.typical = 6;
  o.atypical = 2;
  o.methods = {eval::Method::FeatureAnalysis, eval::Method::Full};
  o.parameters.s = 3;
  return o;
}
} // namespace

class SmallTrainingSetTest : public QObject {
  Q_OBJECT
private slots:
  void trainsOnTheTypicalAndPredictsTheAtypical() {
    const TrainingSet set = sexedToySet();
    const SmallSetResult r = runSmallTrainingSet(set, quick());
    QCOMPARE(r.sex, std::string("female")); // the sex with more subjects
    // The ranking, recomputed: Mahalanobis of each woman's measurements on all women's Gaussian.
    const Measurer measurer(set.templateMesh.faces, set.measurementSet);
    std::vector<int> women;
    for (std::size_t i = 0; i < set.subjects.size(); ++i)
      if (i % 3 != 0) women.push_back(int(i));
    Eigen::MatrixXd values(Eigen::Index(women.size()), measurer.count());
    for (std::size_t k = 0; k < women.size(); ++k)
      values.row(Eigen::Index(k)) = measurer.measureAll(set.subjects[std::size_t(women[k])].vertices).transpose();
    const MeasurementGaussian gaussian(measurementStatistics(values));
    std::vector<std::pair<double, std::string>> ranked;
    for (std::size_t k = 0; k < women.size(); ++k)
      ranked.emplace_back(gaussian.mahalanobis(values.row(Eigen::Index(k)).transpose()),
                          set.subjects[std::size_t(women[k])].id);
    std::sort(ranked.begin(), ranked.end());
    QCOMPARE(r.trainingIds.size(), std::size_t(6));
    for (std::size_t k = 0; k < 6; ++k) {
      QCOMPARE(r.trainingIds[k], ranked[k].second);
      QVERIFY(std::abs(r.trainingMahalanobis[k] - ranked[k].first) < 1e-9);
    }
    QCOMPARE(r.testIds, (std::vector<std::string>{ranked.back().second, ranked[ranked.size() - 2].second}));
    // Each atypical subject through each method, with its body and the distance to its truth.
    QCOMPARE(r.run.outcomes.size(), std::size_t(2));
    for (const auto& outcome : r.run.outcomes) {
      QCOMPARE(outcome.size(), std::size_t(2));
      for (const MethodOutcome& m : outcome) {
        QCOMPARE(m.vertices.rows(), set.templateMesh.vertices.rows());
        QVERIFY(m.vertexError.has_value());
      }
    }
  }

  void refusesWhatItCannotRun() {
    TrainingSet set = sexedToySet();
    SmallSetOptions o = quick();
    o.sex = "male";
    o.typical = 8; // 8 men, 10 needed
    try {
      runSmallTrainingSet(set, o);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(std::string(e.what()).find("has 8 male subjects; the small-set experiment needs 10") !=
                   std::string::npos,
               e.what());
    }
    for (TrainingSubject& s : set.subjects) s.metadata.clear();
    QVERIFY_THROWS_EXCEPTION(InputError, runSmallTrainingSet(set, quick()));
  }
};

QTEST_APPLESS_MAIN(SmallTrainingSetTest)
#include "SmallTrainingSetTest.moc"
