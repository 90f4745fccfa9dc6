// The evaluation's summaries and reports on a hand-made result with known numbers: summarise()
// (mean over every given error, per-measurement mean / sample std / max, pooled vertex error,
// the outside share), the JSON report in its documented schema, and the Markdown tables in the
// layout of the paper's Tables 2 and 3.
#include "core/eval/JsonReport.h"
#include "core/eval/MarkdownReport.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace mensura::eval;
using mensura::HeightDefinition;
using mensura::JsonDocument;
using mensura::JsonNode;
using mensura::MeasurementDefinition;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

MethodOutcome outcome(Method method, std::vector<double> errors, double seconds, bool pastL,
                      std::optional<DistanceSummary> vertexError = std::nullopt) {
  MethodOutcome o;
  o.method = method;
  o.absoluteErrors = std::move(errors);
  o.achieved = Eigen::VectorXd::Zero(Eigen::Index(o.absoluteErrors.size()));
  o.seconds = seconds;
  o.verdict.pastL = pastL;
  o.vertexError = vertexError;
  return o;
}

MeasurementDefinition definition(std::string name, std::string label) {
  MeasurementDefinition m;
  m.name = std::move(name);
  m.label = std::move(label);
  m.shape = HeightDefinition{0, -1};
  return m;
}

// Two measurements, methods fa and full; `close` with two inputs, `real` with two (and truths).
EvaluationResult handMade() {
  EvaluationResult r;
  r.setName = "hand";
  r.trainingSubjects = 10;
  r.heldOutSubjects = 2;
  r.pcaComponents = 9;
  r.checkedComponents = 4;
  r.measurements = {definition("stature", "Stature"), definition("waist", "Waist")};
  r.methods = {Method::FeatureAnalysis, Method::Full};
  ProtocolRun close;
  close.protocol = parseProtocols("close").front();
  close.inputs.resize(2);
  close.outcomes = {{outcome(Method::FeatureAnalysis, {1.0, 3.0}, 0.01, false),
                     outcome(Method::Full, {0.1, 0.3}, 1.0, true)},
                    {outcome(Method::FeatureAnalysis, {2.0, 6.0}, 0.03, false),
                     outcome(Method::Full, {0.2, nan}, 3.0, false)}};
  ProtocolRun real;
  real.protocol = parseProtocols("real").front();
  real.inputs.resize(2);
  real.outcomes = {{outcome(Method::FeatureAnalysis, {4.0, 8.0}, 0.02, false, DistanceSummary{2, 3, 10}),
                    outcome(Method::Full, {0.004, 1.0}, 2.0, false, DistanceSummary{1, 2, 5})},
                   {outcome(Method::FeatureAnalysis, {6.0, 12.0}, 0.02, false, DistanceSummary{4, 4, 7}),
                    outcome(Method::Full, {0.002, 3.0}, 2.0, false, DistanceSummary{3, 2, 6})}};
  r.protocols = {close, real};
  return r;
}

} // namespace

class EvaluationReportTest : public QObject {
  Q_OBJECT
private slots:
  void summariesHaveTheKnownValues() {
    const EvaluationResult r = handMade();
    const MethodSummary fa = summarise(r.protocols[0], 0), full = summarise(r.protocols[0], 1);
    QCOMPARE(fa.meanError, 3.0);                      // (1 + 3 + 2 + 6) / 4
    QVERIFY(std::abs(full.meanError - 0.2) < 1e-12); // (0.1 + 0.3 + 0.2) / 3: NaN skipped
    QCOMPARE(fa.perMeasurement[1].mean, 4.5);
    QVERIFY(std::abs(fa.perMeasurement[1].std - std::sqrt(4.5)) < 1e-12); // sample std of 3, 6
    QCOMPARE(fa.perMeasurement[1].max, 6.0);
    QCOMPARE(full.perMeasurement[1].count, 1);
    QCOMPARE(fa.secondsPerBody, 0.02);
    QCOMPARE(full.outsideShare, 0.5);
    QCOMPARE(full.pastLShare, 0.5);
    QVERIFY(!fa.vertexError);
    const MethodSummary realFa = summarise(r.protocols[1], 0);
    QVERIFY(realFa.vertexError);
    QCOMPARE(realFa.vertexError->meanAbsolute, 3.0);          // mean of 2, 4
    QCOMPARE(realFa.vertexError->rms, std::sqrt(12.5));       // sqrt((9 + 16) / 2)
    QCOMPARE(realFa.vertexError->maxAbsolute, 10.0);
  }

  void jsonFollowsTheIssueSchema() {
    const EvaluationResult r = handMade();
    const JsonDocument doc = mensura::parseJson(mensura::writeJson(evaluationJson(r)), "report");
    const JsonNode root = doc.root();
    root.allowOnly({"protocols"});
    const auto protocols = root.get("protocols").members();
    QCOMPARE(protocols.size(), std::size_t(2));
    QCOMPARE(protocols[0].first, std::string("close"));
    QCOMPARE(protocols[1].first, std::string("real"));
    for (const auto& [name, methods] : protocols) {
      const auto ms = methods.members();
      QCOMPARE(ms.size(), std::size_t(2));
      QCOMPARE(ms[0].first, std::string("fa"));
      QCOMPARE(ms[1].first, std::string("full"));
      for (const auto& [method, m] : ms) {
        m.allowOnly({"mean_error_mm", "per_measurement", "vertex_error_mm", "seconds_per_body",
                     "outside_shape_space"});
        for (const auto& [measurement, e] : m.get("per_measurement").members()) {
          e.allowOnly({"mean", "std", "max"});
          QVERIFY(e.get("max").asNumber() >= e.get("mean").asNumber());
        }
        QCOMPARE(m.get("vertex_error_mm").isNull(), name == "close");
      }
    }
    const JsonNode closeFull = root.get("protocols").get("close").get("full");
    QVERIFY(std::abs(closeFull.get("mean_error_mm").asNumber() - 0.2) < 1e-12);
    QCOMPARE(closeFull.get("outside_shape_space").asNumber(), 0.5);
    QCOMPARE(closeFull.get("seconds_per_body").asNumber(), 2.0);
    QCOMPARE(closeFull.get("per_measurement").get("waist").get("mean").asNumber(), 0.3);
    const JsonNode realFa = root.get("protocols").get("real").get("fa");
    realFa.get("vertex_error_mm").allowOnly({"mean_abs", "rms", "max"});
    QCOMPARE(realFa.get("vertex_error_mm").get("max").asNumber(), 10.0);
    QCOMPARE(realFa.get("per_measurement").get("stature").get("mean").asNumber(), 5.0);
  }

  void markdownHasTheTablesOfThePaper() {
    const std::string md = evaluationMarkdown(handMade(), nullptr, {{"A chart", "plots/a.png"}});
    const QString text = QString::fromStdString(md);
    // Table 2: one column per protocol, one row per method.
    QVERIFY2(text.contains("| | S_close | S_real |\n|---|---:|---:|\n"
                           "| Feature analysis | 3.00 | 7.50 |\n"
                           "| Ours, full | 0.20 | 1.00 |\n"),
             qPrintable(text));
    // Outside the shape space, with the checked component count.
    QVERIFY(text.contains("leading 4 PCA components"));
    QVERIFY(text.contains("| Ours, full | 50% (50% / 0%) | 0% (0% / 0%) |"));
    // Vertex distances on real.
    QVERIFY(text.contains("| Feature analysis | 3.00 | 3.54 | 10.00 |"));
    // Table 3 on real: Avg, Std, Max per method; small values in e-notation as the paper.
    QVERIFY(text.contains("| Measurement | Feature analysis Avg. | Std. | Max. | Ours, full Avg. "
                          "| Std. | Max. |"));
    QVERIFY2(text.contains("| Stature | 5.00 | 1.41 | 6.00 | 3.00e-03 | 1.41e-03 | 4.00e-03 |"),
             qPrintable(text));
    QVERIFY(text.contains("![A chart](plots/a.png)"));
  }
};

QTEST_APPLESS_MAIN(EvaluationReportTest)
#include "EvaluationReportTest.moc"
