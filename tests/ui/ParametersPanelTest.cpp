// The one table of prediction-parameter limits (core/fit/PredictionParameterTable), walked
// through all four of its readers: for every row, its bounds are accepted and a value just
// beyond either is refused, with the range in the message, by the predictor, by the CLI's
// options (the real mensura-cli), by design files, and the designer's panel offers exactly the
// table's range.
#include "ui/ParametersPanel.h"

#include "core/common/InputError.h"
#include "core/common/NumberText.h"
#include "core/fit/PredictionParameterTable.h"
#include "core/io/Json.h"
#include "tests/app/CliRun.h"
#include "tests/ui/TestPopulation.h"
#include "ui/Design.h"

#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {

// The values to try for a row: its bounds (accepted) and just beyond each (refused).
struct Probe {
  double value;
  bool inside;
};
std::vector<Probe> probesOf(const ParameterRange& row) {
  const double step = row.integer() ? 1.0 : (row.max - row.min) * 1e-3;
  return {{row.min, true}, {row.max, true}, {row.min - step, false}, {row.max + step, false}};
}

// A number written so that it reads back as the same double.
std::string exact(double v) {
  return writeJson(JsonValue(v), JsonStyle::Compact);
}

} // namespace

class ParametersPanelTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString model_;

public:
  static void initMain() { qputenv("QT_QPA_PLATFORM", "offscreen"); } // plain widgets only

private slots:
  void initTestCase() {
    model_ = dir_.filePath("cylinders.mensura-model");
    const auto train = test::runCli({"train", "--set", QString(MENSURA_TEST_DATA_DIR) +
                                                           "/sets/cylinders", "--out", model_,
                                     "--quiet"});
    QVERIFY2(train.exitCode == 0, qPrintable(train.err));
    QFile f(dir_.filePath("m.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"units": "mm", "values": {"stature": 1200}})");
  }

  void thePredictorChecksTheTable() {
    const Predictor predictor(test::testModel(), false);
    const Targets targets(std::size_t(test::testModel()->measurementCount()));
    for (const ParameterRange& row : predictionParameterTable())
      for (const Probe& probe : probesOf(row)) {
        PredictionParameters p;
        p.method = Method::FeatureAnalysis; // the check comes first; fa makes the rest instant
        row.set(p, probe.value);
        if (probe.inside) {
          predictor.predict(targets, p);
          continue;
        }
        try {
          predictor.predict(targets, p);
          QFAIL(qPrintable(QString(row.name) + " = " + QString::number(probe.value)));
        } catch (const std::invalid_argument& e) {
          QVERIFY2(QString(e.what()).contains(QString::fromStdString(row.rangeText())), e.what());
        }
      }
  }

  void theCliChecksTheTable() {
    for (const ParameterRange& row : predictionParameterTable()) {
      if (!row.option) continue; // not a CLI option (the stage-1 mesh interval)
      for (const Probe& probe : probesOf(row)) {
        const QString value = QString::fromStdString(exact(probe.value));
        const auto run = test::runCli({"predict", "--model", model_, "--measurements",
                                       dir_.filePath("m.json"), "--out", dir_.filePath("b.ply"),
                                       "--method", "fa", "--quiet", QString("--") + row.option,
                                       value});
        if (probe.inside) {
          QVERIFY2(run.exitCode == 0, qPrintable(QString(row.option) + " " + value + ": " + run.err));
        } else {
          QVERIFY2(run.exitCode == 2, qPrintable(QString(row.option) + " " + value + ": " + run.err));
          QVERIFY2(run.err.contains(QString("--") + row.option + " must be ") &&
                       run.err.contains(QString::fromStdString(row.rangeText())),
                   qPrintable(run.err));
        }
      }
    }
  }

  void designFilesCheckTheTable() {
    for (const char* name : {"l", "lambda", "s", "maxIterations"}) {
      const ParameterRange& row = *findParameterRange(name);
      for (const Probe& probe : probesOf(row)) {
        // (Not a raw string: moc misreads one that ends in a quote, and drops the class.)
        const std::string json = "{\"format\": \"mensura-design\", \"version\": 1, "
                                 "\"parameters\": {\"" +
                                 std::string(name) + "\": " + exact(probe.value) + "}}";
        try {
          const Design d = designFromJson(parseJson(json, "d.json"));
          QVERIFY2(probe.inside, qPrintable(QString::fromStdString(json)));
          QCOMPARE(row.get(d.parameters), probe.value);
        } catch (const InputError& e) {
          QVERIFY2(!probe.inside, e.what());
          QVERIFY2(QString(e.what()).contains(QString::fromStdString(row.rangeText())), e.what());
        }
      }
    }
  }

  void thePanelOffersTheTable() {
    DesignSession session;
    ParametersPanel panel(session);
    const auto expect = [](const auto* box, const char* name) {
      const ParameterRange& row = *findParameterRange(name);
      QCOMPARE(double(box->minimum()), row.min);
      QCOMPARE(double(box->maximum()), row.max);
      QVERIFY(box->toolTip().contains(QString::fromStdString(row.rangeText())));
    };
    const auto* l = panel.findChild<QDoubleSpinBox*>("l");
    auto* lambda = panel.findChild<QDoubleSpinBox*>("lambda");
    auto* s = panel.findChild<QSpinBox*>("s");
    const auto* iterations = panel.findChild<QSpinBox*>("maxIterations");
    QVERIFY(l && lambda && s && iterations);
    expect(l, "l");
    expect(lambda, "lambda");
    expect(s, "s");
    expect(iterations, "maxIterations");
    // What the panel can set, the predictor accepts: λ at the top of its box included.
    lambda->setValue(lambda->maximum());
    s->setValue(s->maximum());
    QCOMPARE(session.parameters().lambda, findParameterRange("lambda")->max);
    checkPredictionParameters(session.parameters());
  }
};

QTEST_MAIN(ParametersPanelTest)
#include "ParametersPanelTest.moc"
