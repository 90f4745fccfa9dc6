// The evaluation's JSON report on a hand-made result with known numbers, in its documented
// schema (docs/evaluation.md).
#include "core/eval/JsonReport.h"

#include "HandMadeEvaluation.h"

#include <QtTest>

using namespace mensura::eval;
using namespace mensura::eval::test;
using mensura::JsonDocument;
using mensura::JsonNode;

class JsonReportTest : public QObject {
  Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(JsonReportTest)
#include "JsonReportTest.moc"
