// Runs the real mensura-cli: `manikins` on a model of the analytic cylinder set writes the
// family of known size (2k axis ends or 2^k corners) as meshes the model's topology and a CSV
// whose key targets lie on the coverage ellipsoid; bad keys and coverages are usage errors.
#include "core/io/CsvTable.h"
#include "core/io/MeshFile.h"
#include "tests/app/CliRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;

namespace {
const QString setDir = QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders";
}

class ManikinsCommandTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString model_;

private slots:
  void initTestCase() {
    model_ = dir_.filePath("cylinders.mensura-model");
    const auto train = test::runCli({"train", "--set", setDir, "--out", model_, "--quiet"});
    QVERIFY2(train.exitCode == 0, qPrintable(train.err));
  }

  void aFamilyOfKnownSize_data() {
    QTest::addColumn<QString>("layout");
    QTest::addColumn<int>("bodies");
    QTest::newRow("axis ends") << "ends" << 4;
    QTest::newRow("corners") << "corners" << 4;
  }
  void aFamilyOfKnownSize() {
    QFETCH(QString, layout);
    QFETCH(int, bodies);
    const QString out = dir_.filePath("family-" + layout);
    const auto run = test::runCli({"manikins", "--model", model_, "--key", "stature,waist",
                                   "--coverage", "0.95", "--layout", layout, "--out-dir", out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains(QString("%1 manikins").arg(bodies)), qPrintable(run.out));
    const CsvTable csv = CsvTable::read((out + "/manikins.csv").toStdString());
    QCOMPARE(int(csv.rowCount()), bodies);
    const TriangleMesh first = readMesh((out + "/manikin-01.ply").toStdString());
    for (int b = 1; b <= bodies; ++b) {
      const QString mesh = out + QString("/manikin-%1.ply").arg(b, 2, 10, QChar('0'));
      QVERIFY2(QFile::exists(mesh), qPrintable(mesh));
      QCOMPARE(readMesh(mesh.toStdString()).faces, first.faces);
    }
    // The targets are symmetric about the population's mean: their average is the mean.
    const std::size_t stature = *csv.findColumn("target_stature");
    double sum = 0, low = 1e9, high = 0;
    for (std::size_t r = 0; r < csv.rowCount(); ++r) {
      const double v = csv.number(r, stature);
      sum += v;
      low = std::min(low, v);
      high = std::max(high, v);
    }
    QVERIFY(high > low + 10.0);
    QVERIFY(std::abs(sum / bodies - 0.5 * (low + high)) < 1e-3 * high);
    QVERIFY(!QFile::exists(out + QString("/manikin-%1.ply").arg(bodies + 1, 2, 10, QChar('0'))));
  }

  void badChoicesAreUsageErrors() {
    const auto unknown = test::runCli({"manikins", "--model", model_, "--key", "stature,nosuch",
                                       "--out-dir", dir_.filePath("x")});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("nosuch"), qPrintable(unknown.err));
    const auto coverage = test::runCli({"manikins", "--model", model_, "--coverage", "1.5",
                                        "--key", "stature", "--out-dir", dir_.filePath("x")});
    QCOMPARE(coverage.exitCode, 2);
    QVERIFY2(coverage.err.contains("coverage"), qPrintable(coverage.err));
  }
};

QTEST_GUILESS_MAIN(ManikinsCommandTest)
#include "ManikinsCommandTest.moc"
