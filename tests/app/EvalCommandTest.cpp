// Runs the real mensura-cli binary: `eval` on a small toy population written to a temporary
// folder (every method on close, a Mahalanobis shell and real), checking the JSON report against
// its documented schema and the Markdown tables, that full fits the digital measurements of held-out
// subjects more closely than feature analysis, the --help defaults, and a usage error.
#include "core/io/Json.h"
#include "core/io/TrainingSetFile.h"
#include "tests/core/model/ToyPopulation.h"
#include "tests/app/CliRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;

namespace {

using Run = mensura::test::CliRun;

Run cli(const QStringList& arguments) {
  return mensura::test::runCli(QStringList{"eval"} + arguments, 120000);
}

} // namespace

class EvalCommandTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString set_;

private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    set_ = dir_.filePath("toy");
    writeTrainingSet(set_.toStdString(), test::toyTrainingSet(24, 1500, 5));
  }

  void writesTheReports() {
    const QString json = dir_.filePath("out.json"), md = dir_.filePath("out.md");
    const Run run = cli({"--set", set_, "--holdout", "4", "--samples", "4", "--protocols",
                         "close,2,real", "--methods", "fa,sgplvm,pca,full", "--latent", "2",
                         "--sgplvm-iterations", "60", "--seed", "3", "--json", json, "--markdown",
                         md, "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const JsonDocument doc = parseJson(file.readAll().toStdString(), json.toStdString());
    const JsonNode protocols = doc.root().get("protocols");
    QCOMPARE(protocols.size(), std::size_t(3));
    for (const char* p : {"close", "2", "real"})
      for (const char* m : {"fa", "sgplvm", "pca", "full"}) {
        const JsonNode node = protocols.get(p).get(m);
        node.allowOnly({"mean_error_mm", "per_measurement", "vertex_error_mm", "seconds_per_body",
                        "outside_shape_space"});
        QVERIFY(node.get("mean_error_mm").asNumber() >= 0.0);
        QCOMPARE(node.get("per_measurement").size(), std::size_t(7)); // the toy's measurements
        QCOMPARE(node.get("vertex_error_mm").isNull(), std::string(p) != "real");
        const double outside = node.get("outside_shape_space").asNumber();
        QVERIFY(outside >= 0.0 && outside <= 1.0);
      }
    // The full pipeline fits held-out subjects' own measurements better than feature analysis.
    QVERIFY(protocols.get("real").get("full").get("mean_error_mm").asNumber() <
            protocols.get("real").get("fa").get("mean_error_mm").asNumber());
    QFile markdown(md);
    QVERIFY(markdown.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(markdown.readAll());
    QVERIFY(text.contains("| | S_close | S_2 | S_real |"));
    QVERIFY(text.contains("| Measurement | Feature analysis Avg. | Std. | Max. | SGPLVM Avg."));
  }

  void helpListsTheDefaults() {
    const Run run = cli({"--help"});
    QCOMPARE(run.exitCode, 0);
    for (const char* d : {"(default: close,2,4,real,meas)", "(default: 200)",
                          "(default: fa,sgplvm,pca,full)", "(default: 50)"})
      QVERIFY2(run.out.contains(d), d);
  }

  void rejectsAnUnknownProtocol() {
    const Run run = cli({"--set", set_, "--protocols", "close,far"});
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.contains("far"), qPrintable(run.err));
  }
};

QTEST_GUILESS_MAIN(EvalCommandTest)
#include "EvalCommandTest.moc"
