// The one prediction report (core/io/PredictionReport): written, then read back as JSON, every
// field where the format says, with the signs and sources of a known result.
#include "core/io/PredictionReport.h"

#include <QtTest>

using namespace mensura;

namespace {

Model twoMeasurementModel() {
  Model model;
  model.name = "two";
  MeasurementDefinition stature;
  stature.name = "stature";
  stature.label = "Stature";
  stature.shape = HeightDefinition{0, -1};
  MeasurementDefinition mass;
  mass.name = "body_mass";
  mass.label = "Body weight";
  mass.shape = MassDefinition{1078.0};
  model.measurementSet.measurements = {stature, mass};
  return model;
}

PredictionResult knownResult() {
  PredictionResult r;
  r.method = Method::Full;
  r.measurements.resize(2);
  r.measurements[0].target = 1700.0; // set, met 0.25 mm short
  r.measurements[0].afterFeatureAnalysis = 1690.0;
  r.measurements[0].afterStage1 = 1699.0;
  r.measurements[0].achieved = 1699.75;
  r.measurements[1].inferred = true; // inferred
  r.measurements[1].target = 71.5;
  r.measurements[1].inferredSd = 6.5;
  r.measurements[1].achieved = 72.0;
  r.stage1.iterations = 12;
  r.stage2.rejected = true;
  r.stage2.rejectedBecause = "it fits the given targets worse than its start";
  r.stage2.lambda = 0.2;
  r.featureAnalysis.milliseconds = 1.0;
  r.stage1.milliseconds = 20.0;
  r.stage2.milliseconds = 100.0;
  r.mahalanobis = 2.5;
  r.adjustedTargets.push_back({0, 1701.0, 1700.0, "a triangle"});
  return r;
}

} // namespace

class PredictionReportTest : public QObject {
  Q_OBJECT
private slots:
  void readsBackAsTheFormatSays() {
    PredictionParameters p;
    p.lambda = 0.2;
    p.s = 4;
    const std::string text =
        writeJson(predictionReportToJson(twoMeasurementModel(), p, knownResult(), "M.json"));
    const JsonDocument doc = parseJson(text, "report.json");
    const JsonNode root = doc.root();
    QCOMPARE(root.get("format").asString(), std::string("mensura-report"));
    QCOMPARE(root.get("version").asNumber(), 2.0);
    QCOMPARE(root.get("model").asString(), std::string("two"));
    QCOMPARE(root.get("input").asString(), std::string("M.json"));
    QCOMPARE(root.get("method").asString(), std::string("full"));
    QCOMPARE(root.get("units").asString(), std::string("mm"));
    QCOMPARE(root.get("massUnits").asString(), std::string("kg"));
    QCOMPARE(root.get("parameters").get("lambda").asNumber(), 0.2);
    QCOMPARE(root.get("parameters").get("s").asNumber(), 4.0);

    const JsonNode stature = root.get("measurements").at(0);
    QCOMPARE(stature.get("name").asString(), std::string("stature"));
    QCOMPARE(stature.get("kind").asString(), std::string("height"));
    QCOMPARE(stature.get("source").asString(), std::string("set"));
    QCOMPARE(stature.get("target").asNumber(), 1700.0);
    QCOMPARE(stature.get("afterFeatureAnalysis").asNumber(), 1690.0);
    QCOMPARE(stature.get("afterStage1").asNumber(), 1699.0);
    QCOMPARE(stature.get("achieved").asNumber(), 1699.75);
    QCOMPARE(stature.get("error").asNumber(), -0.25); // achieved - target
    QVERIFY(!stature.has("inferredSd"));

    const JsonNode mass = root.get("measurements").at(1);
    QCOMPARE(mass.get("kind").asString(), std::string("mass"));
    QCOMPARE(mass.get("source").asString(), std::string("inferred"));
    QCOMPARE(mass.get("inferredSd").asNumber(), 6.5);
    QCOMPARE(mass.get("error").asNumber(), 0.5);

    const JsonNode stages = root.get("stages");
    QCOMPARE(stages.get("stage1").get("iterations").asNumber(), 12.0);
    QCOMPARE(stages.get("stage2").get("rejected").asBool(), true);
    QCOMPARE(stages.get("stage2").get("rejectedBecause").asString(),
             std::string("it fits the given targets worse than its start"));
    QCOMPARE(stages.get("stage2").get("lambda").asNumber(), 0.2);
    QVERIFY(!stages.get("stage1").has("rejectedBecause"));
    QCOMPARE(root.get("milliseconds").asNumber(), 121.0);
    QCOMPARE(root.get("mahalanobis").asNumber(), 2.5);
    QVERIFY(root.has("plausibility"));
    QCOMPARE(root.get("contradictions").size(), std::size_t{0});
    const JsonNode adjusted = root.get("adjustedTargets").at(0);
    QCOMPARE(adjusted.get("name").asString(), std::string("stature"));
    QCOMPARE(adjusted.get("given").asNumber(), 1701.0);
    QCOMPARE(adjusted.get("fitted").asNumber(), 1700.0);
  }
};

QTEST_APPLESS_MAIN(PredictionReportTest)
#include "PredictionReportTest.moc"
