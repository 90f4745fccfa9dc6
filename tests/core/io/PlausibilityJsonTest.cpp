// plausibilityToJson: every figure under its name, "plausible" true only when every check
// passed, the checks in order with name, result and detail; and the JSON text reads back equal.
#include "core/io/PlausibilityJson.h"

#include <QtTest>

using namespace mensura;

namespace {
Plausibility known() {
  Plausibility p;
  p.selfIntersections = 3;
  p.largestEdgeStretch = 1.75;
  p.finRatio = 2.5;
  p.finVertex = 812;
  p.roughness = 1234.5;
  p.roughnessPercentile = 104.0;
  p.leadingMahalanobis = 6.25;
  p.mahalanobisPercentile = 97.0;
  p.checks = {{"no self-intersections", false, "3 intersecting triangle pairs"},
              {"no fins", false, "a vertex bent 2.5 times"},
              {"legs of equal length", true, "left 801 mm, right 800 mm"}};
  return p;
}

double number(const JsonValue& v, const char* key) { return v.find(key)->asNumber(); }
} // namespace

class PlausibilityJsonTest : public QObject {
  Q_OBJECT
private slots:
  void everyFigureAndCheck() {
    const JsonValue json = plausibilityToJson(known());
    QCOMPARE(json.find("plausible")->asBool(), false);
    QCOMPARE(number(json, "selfIntersections"), 3.0);
    QCOMPARE(number(json, "largestEdgeStretch"), 1.75);
    QCOMPARE(number(json, "finRatio"), 2.5);
    QCOMPARE(number(json, "finVertex"), 812.0);
    QCOMPARE(number(json, "roughness"), 1234.5);
    QCOMPARE(number(json, "roughnessPercentile"), 104.0);
    QCOMPARE(number(json, "leadingMahalanobis"), 6.25);
    QCOMPARE(number(json, "mahalanobisPercentile"), 97.0);
    const JsonValue::Array& checks = json.find("checks")->asArray();
    QCOMPARE(checks.size(), std::size_t(3));
    QCOMPARE(checks[1].find("name")->asString(), std::string("no fins"));
    QCOMPARE(checks[1].find("passed")->asBool(), false);
    QCOMPARE(checks[2].find("passed")->asBool(), true);
    QCOMPARE(checks[2].find("detail")->asString(), std::string("left 801 mm, right 800 mm"));
    QCOMPARE(parseJson(writeJson(json), "test").value, json);
  }

  void plausibleWhenEveryCheckPassed() {
    Plausibility p = known();
    for (PlausibilityCheck& c : p.checks) c.passed = true;
    QCOMPARE(plausibilityToJson(p).find("plausible")->asBool(), true);
    // No checks at all (a model without its plausibility reference): nothing failed.
    QCOMPARE(plausibilityToJson(Plausibility{}).find("plausible")->asBool(), true);
    QCOMPARE(plausibilityToJson(Plausibility{}).find("checks")->size(), std::size_t(0));
  }
};

QTEST_APPLESS_MAIN(PlausibilityJsonTest)
#include "PlausibilityJsonTest.moc"
