// Prediction parameters in JSON (core/io/PredictionParametersJson): read by the table's names and
// ranges, refused outside them with the file, the line and the range, and written back exactly.
#include "core/io/PredictionParametersJson.h"

#include "core/common/InputError.h"
#include "core/fit/PredictionParameterTable.h"

#include <QtTest>

using namespace mensura;

namespace {

const std::initializer_list<std::string_view> designFields = {"method", "l", "lambda", "s",
                                                              "maxIterations"};

std::string exact(double v) { // reads back as the same double
  return writeJson(JsonValue(v), JsonStyle::Compact);
}

// The message reading `json` gives, or "" when it reads.
QString errorOf(const std::string& json) {
  try {
    PredictionParameters p;
    readPredictionParameters(parseJson(json, "d.json").root(), designFields, p);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

class PredictionParametersJsonTest : public QObject {
  Q_OBJECT
private slots:
  void roundTrips() {
    PredictionParameters p;
    p.method = Method::Pca;
    p.l = 2.5;
    p.lambda = 0.25;
    p.s = 7;
    p.maxIterations = 321;
    const std::string text = writeJson(predictionParametersToJson(p, designFields));
    PredictionParameters back;
    readPredictionParameters(parseJson(text, "p.json").root(), designFields, back);
    QCOMPARE(back.method, Method::Pca);
    QCOMPARE(back.l, 2.5);
    QCOMPARE(back.lambda, 0.25);
    QCOMPARE(back.s, 7);
    QCOMPARE(back.maxIterations, 321);
    // Fields not named keep their values.
    QCOMPARE(back.gradientTolerance, PredictionParameters{}.gradientTolerance);
  }

  void refusesWhatTheTableRefuses() {
    QCOMPARE(errorOf(R"({"s": 1000000000})"),
             QString("d.json:1: \"s\" must be a whole number from 1 to 100"));
    QVERIFY(errorOf(R"({"s": 2.5})").contains("whole number"));
    QCOMPARE(errorOf(R"({"lambda": 1})"), QString("d.json:1: \"lambda\" must be from 0 to 0.99"));
    QVERIFY(errorOf(R"({"lambda": 1e6})").contains("from 0 to 0.99"));
    QVERIFY(errorOf(R"({"l": 0})").contains("from 0.1 to 100 SD"));
    QVERIFY(errorOf(R"({"method": "gradient"})").contains("must be fa, pca or full"));
    // Only the named fields: a design keeps no tolerances.
    QVERIFY(errorOf(R"({"gradientTolerance": 0.1})").contains("gradientTolerance"));
    QVERIFY(errorOf("{\"maxIterations\": 100,\n \"s\": 0}").startsWith("d.json:2:"));
  }

  void everyRowReadsItsBoundsAndNothingBeyond() {
    for (const ParameterRange& row : predictionParameterTable()) {
      const std::initializer_list<std::string_view> fields = {row.name};
      for (const double inside : {row.min, row.max}) {
        PredictionParameters p;
        readPredictionParameters(
            parseJson("{\"" + std::string(row.name) + "\": " + exact(inside) + "}", "t")
                .root(),
            fields, p);
        QCOMPARE(row.get(p), inside);
      }
      const double step = row.integer() ? 1.0 : std::max(1e-9, (row.max - row.min) * 1e-6);
      for (const double outside : {row.min - step, row.max + step}) {
        PredictionParameters p;
        const JsonDocument doc =
            parseJson("{\"" + std::string(row.name) + "\": " + exact(outside) + "}", "t");
        QVERIFY_THROWS_EXCEPTION(InputError, readPredictionParameters(doc.root(), fields, p));
      }
    }
  }
};

QTEST_APPLESS_MAIN(PredictionParametersJsonTest)
#include "PredictionParametersJsonTest.moc"
