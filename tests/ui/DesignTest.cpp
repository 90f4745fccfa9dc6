#include "ui/Design.h"

#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "core/measure/MeasurementDefinition.h"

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
  // What mensura-cli measure --json writes opens as a design pinning those measurements.
  void aMeasurementsFileOpensAsADesign() {
    QTemporaryDir dir;
    const QString path = dir.filePath("scan.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"units": "in", "measurements": {"stature": 70, "waist": null}})");
    file.close();
    MeasurementSet set;
    for (const char* name : {"stature", "waist"}) {
      MeasurementDefinition m;
      m.name = name;
      set.measurements.push_back(m);
    }
    const Design d = readDesignFile(path.toStdString(), &set);
    QCOMPARE(d.targets.size(), std::size_t{1});
    QCOMPARE(d.targets.at("stature"), 1778.0);
    QCOMPARE(d.unit, LengthUnit::Inch);
    QVERIFY_THROWS_EXCEPTION(InputError, readDesignFile(path.toStdString()));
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
