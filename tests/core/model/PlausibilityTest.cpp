// The plausibility checks against known defects made on purpose: a fin pulled out of a body, an
// arm pushed into the chest, a crotch above the buttocks, legs of two lengths; and bodies of the
// population itself, which pass.
#include "core/model/Plausibility.h"

#include "core/measure/Measurer.h"
#include "core/model/Training.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <QtTest>

#include <algorithm>

using namespace mensura;

namespace {

const PlausibilityCheck* find(const Plausibility& p, const std::string& name) {
  const auto it = std::find_if(p.checks.begin(), p.checks.end(),
                               [&](const PlausibilityCheck& c) { return c.name == name; });
  return it == p.checks.end() ? nullptr : &*it;
}

bool passes(const Plausibility& p, const std::string& name) {
  const PlausibilityCheck* c = find(p, name);
  if (!c) qFatal("no check named %s", name.c_str());
  return c->passed;
}

} // namespace

class PlausibilityTest : public QObject {
  Q_OBJECT
  TrainingSet set_;
  std::shared_ptr<const Model> model_;
  ScaledBasis basis_;
  Vertices heldOut_;

  Plausibility assess(const Vertices& v, const Model& model) const {
    const Measurer measurer(model.faces, model.measurementSet);
    Eigen::VectorXd values(measurer.count());
    std::vector<MeasurementDefect> defects;
    for (int i = 0; i < measurer.count(); ++i) {
      const Linearisation lin = measurer.linearise(i, v);
      values(i) = lin.value;
      defects.push_back(lin.defect);
    }
    return PlausibilityJudge(model, basis_).assess(v, values, defects);
  }
  int vertex(const char* landmark) const { return model_->measurementSet.landmarks.at(landmark); }

private slots:
  void initTestCase() {
    synth::SyntheticOptions options;
    options.subjects = 31;
    options.seed = 4;
    options.resolution = synth::Resolution::Low;
    set_ = synth::generateSyntheticPopulation(options);
    heldOut_ = set_.subjects.back().vertices;
    set_.subjects.pop_back();
    model_ = std::make_shared<const Model>(trainModel(set_));
    basis_ = scaledBasis(model_->shapeSpace);
  }

  void referenceDescribesTheTrainingBodies() {
    const PlausibilityReference& r = model_->plausibility;
    QCOMPARE(r.roughness.size(), Eigen::Index(30));
    QVERIFY(std::is_sorted(r.roughness.begin(), r.roughness.end()));
    QVERIFY(r.leadingComponents >= 1 && r.leadingComponents <= model_->componentCount());
    QCOMPARE(r.vertexBend.size(), Eigen::Index(model_->vertexCount()));
    QCOMPARE(model_->sex, std::string("mixed"));
    // A training body is its own reference: no fin, roughness within the range.
    const Plausibility p = assess(set_.subjects[3].vertices, *model_);
    QVERIFY(p.finRatio <= 1.0 + 1e-6);
    QVERIFY(p.roughnessPercentile <= 100.0);
  }

  void bodiesOfThePopulationArePlausible() {
    for (const Vertices& v : {heldOut_, set_.subjects[0].vertices, set_.subjects[7].vertices}) {
      const Plausibility p = assess(v, *model_);
      QVERIFY2(p.plausible(), qPrintable(QString::fromStdString(
                                  p.failures().empty() ? "" : p.failures().front())));
      QCOMPARE(p.selfIntersections, 0);
      QVERIFY(p.largestEdgeStretch > 0.5 && p.largestEdgeStretch < 2.0);
      QVERIFY(p.mahalanobisPercentile >= 0.0 && p.mahalanobisPercentile <= 100.0);
    }
  }

  void aFinIsCaught() {
    // The buttock point pulled 60 mm out along its normal direction (away from the body's axis).
    Vertices v = heldOut_;
    const int tip = vertex("buttock_point_right");
    Eigen::RowVector3d out = v.row(tip);
    out(1) = 0.0;
    v.row(tip) += 60.0 * out.normalized();
    const Plausibility p = assess(v, *model_);
    QVERIFY(!passes(p, "no fins"));
    QCOMPARE(p.finVertex, tip);
    QVERIFY(!p.plausible());
  }

  void aSelfIntersectionIsCaught() {
    // The right hand and forearm moved into the hip.
    Vertices v = heldOut_;
    const Eigen::RowVector3d wrist = v.row(vertex("stylion_right"));
    const Eigen::RowVector3d hip = v.row(vertex("trochanterion_right"));
    for (int i = 0; i < v.rows(); ++i)
      if ((v.row(i) - wrist).norm() < 120.0) v.row(i) += hip - wrist;
    const Plausibility p = assess(v, *model_);
    QVERIFY(p.selfIntersections > 0);
    QVERIFY(!passes(p, "no self-intersections"));
  }

  void aCrotchAboveTheButtocksIsCaught() {
    // The two landmarks swapped: the check reads the landmarks' heights.
    Model swapped = *model_;
    std::swap(swapped.measurementSet.landmarks.at("crotch"),
              swapped.measurementSet.landmarks.at("buttock_point_right"));
    QVERIFY(passes(assess(heldOut_, *model_), "crotch below the buttock point"));
    QVERIFY(!passes(assess(heldOut_, swapped), "crotch below the buttock point"));
  }

  void legsOfTwoLengthsAreCaught() {
    const Measurer measurer(model_->faces, model_->measurementSet);
    Eigen::VectorXd values = measurer.measureAll(heldOut_);
    const std::vector<MeasurementDefect> none(std::size_t(values.size()), MeasurementDefect::None);
    const PlausibilityJudge judge(*model_, basis_);
    QVERIFY(passes(judge.assess(heldOut_, values, none), "legs of equal length"));
    values(model_->measurementSet.indexOf("lower_leg_length_left")) *= 1.06; // ~3 % of the leg
    QVERIFY(!passes(judge.assess(heldOut_, values, none), "legs of equal length"));
    // A broken girth fails its own check.
    std::vector<MeasurementDefect> broken = none;
    broken[std::size_t(model_->measurementSet.indexOf("buttock_circumference"))] =
        MeasurementDefect::OpenChain;
    QVERIFY(!passes(judge.assess(heldOut_, values, broken), "girths are closed loops"));
  }
};

QTEST_APPLESS_MAIN(PlausibilityTest)
#include "PlausibilityTest.moc"
