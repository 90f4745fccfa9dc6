#include "ui/Design.h"

#include "core/common/InputError.h"
#include "core/io/Json.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
Design sample() {
  Design d;
  d.model = "test cylinders";
  d.targets = {{"stature", 1755.5}, {"waist_circumference", 812.25}};
  d.parameters.method = Method::Pca;
  d.parameters.l = 2.5;
  d.parameters.lambda = 0.2;
  d.parameters.s = 4;
  d.parameters.maxIterations = 250;
  d.unit = LengthUnit::Inch;
  return d;
}

// The message designFromJson throws for `text`, or "" when it reads.
QString errorOf(const std::string& text) {
  try {
    designFromJson(parseJson(text, "d.json"));
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}
} // namespace

class DesignTest : public QObject {
  Q_OBJECT
private slots:
  void roundTripsThroughAFile() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("x.mensura-design.json").toStdString();
    writeDesignFile(path, sample());
    QVERIFY(readDesignFile(path) == sample());
  }
  void methodNames() {
    for (const Method m : {Method::FeatureAnalysis, Method::Pca, Method::Full})
      QCOMPARE(methodFromString(toString(m)), std::optional<Method>(m));
    QVERIFY(!methodFromString("gradient"));
  }
  void missingPartsTakeTheDefaults() {
    const Design d = designFromJson(parseJson(R"({"format": "mensura-design", "version": 1})", "d.json"));
    QVERIFY(d.targets.empty());
    QCOMPARE(d.parameters.l, PredictionParameters{}.l);
    QCOMPARE(d.parameters.method, Method::Full);
  }
  void badDesignsAreExplained() {
    QVERIFY(errorOf(R"({"format": "something-else", "version": 1})").contains("mensura-design"));
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 7})").contains("newer"));
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 1, "targets": {"stature": -3}})")
                .contains("positive"));
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 1, "unit": "furlong"})").contains("unit"));
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 1, "parameters": {"s": 0}})").contains("s"));
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 1, "colour": 1})").contains("colour"));
    // Messages name the file.
    QVERIFY(errorOf(R"({"format": "mensura-design", "version": 7})").contains("d.json"));
  }
  void missingFileNamesThePath() {
    try {
      readDesignFile("/nonexistent/design.json");
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY(QString(e.what()).contains("/nonexistent/design.json"));
    }
  }
};

QTEST_APPLESS_MAIN(DesignTest)
#include "DesignTest.moc"
