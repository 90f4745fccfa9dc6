// Runs the real mensura-cli binary: `bench --suite mass` on real ANSUR II rows, with models of the
// analytic cylinder set given a body mass standing in for the built-in women and men, so that it
// needs no population build. The known answer: the calibrated density is a property of the
// people, not of the model's density. Bodies predicted without their weight have the same shape
// whatever density the model uses, so a model at twice the density must find the same best one.
#include "tests/app/CliRun.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

namespace {
const QString ansur = QString(MENSURA_SHARED_DATA_DIR) + "/ansur2";
}

class BenchMassTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  // The cylinder set with "body_mass" (ANSUR's weightkg) at `density`, trained; returns the model.
  QString cylinderModelWithMass(double density) {
    const QString set = dir_.filePath(QString("cylinders-%1").arg(density));
    std::filesystem::copy(std::string(MENSURA_TEST_DATA_DIR) + "/sets/cylinders", set.toStdString(),
                          std::filesystem::copy_options::recursive);
    QFile file(set + "/measurements.json");
    if (!file.open(QIODevice::ReadOnly)) return {};
    QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    file.close();
    QJsonArray measurements = json["measurements"].toArray();
    measurements.append(QJsonObject{{"name", "body_mass"}, {"label", "Body weight"},
                                    {"ansur_column", "weightkg"}, {"kind", "mass"},
                                    {"density", density}});
    json["measurements"] = measurements;
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
    file.write(QJsonDocument(json).toJson());
    file.close();
    const QString model = set + ".mensura-model";
    const auto train = mensura::test::runCli({"train", "--set", set, "--out", model, "--quiet"});
    return train.exitCode == 0 ? model : QString();
  }

  // The best densities the report gives, women's then men's.
  static QList<double> calibratedDensities(const QString& report) {
    QList<double> out;
    const QRegularExpression best("would best be ([0-9.]+) kg/m\\^3");
    for (auto it = best.globalMatch(report); it.hasNext();) out << it.next().captured(1).toDouble();
    return out;
  }

  mensura::test::CliRun bench(const QString& model, const QString& out) {
    return mensura::test::runCli({"bench", "--suite", "mass", "--ansur", ansur, "--rows", "4",
                                  "--threads", "1", "--model-female", model, "--model-male", model,
                                  "--out", out},
                                 300000);
  }

private slots:
  void theCalibratedDensityIsThePeoples() {
    if (!QFile::exists(ansur + "/ANSUR II FEMALE Public.csv"))
      QSKIP(qPrintable("no ANSUR II data in " + ansur));
    const QString light = cylinderModelWithMass(1000), dense = cylinderModelWithMass(2000);
    QVERIFY(!light.isEmpty() && !dense.isEmpty());
    const auto a = bench(light, dir_.filePath("light.md"));
    QVERIFY2(a.exitCode == 0, qPrintable(a.err));
    const auto b = bench(dense, dir_.filePath("dense.md"));
    QVERIFY2(b.exitCode == 0, qPrintable(b.err));
    // Both sexes, four rows each, the goal counted over them.
    for (const char* sex : {"## female: 4 ANSUR II rows", "## male: 4 ANSUR II rows"})
      QVERIFY2(a.out.contains(sex), qPrintable(a.out));
    QVERIFY2(QRegularExpression("within 1 %: [0-4] of 4\\.").match(a.out).hasMatch(), qPrintable(a.out));
    QVERIFY2(a.out.contains("the model's density 1000.0 kg/m^3"), qPrintable(a.out));
    QVERIFY2(b.out.contains("the model's density 2000.0 kg/m^3"), qPrintable(b.out));
    const QList<double> da = calibratedDensities(a.out), db = calibratedDensities(b.out);
    QCOMPARE(da.size(), 2);
    QCOMPARE(db.size(), 2);
    for (int s = 0; s < 2; ++s) {
      QVERIFY2(da[s] > 0.0, qPrintable(a.out));
      QVERIFY2(std::abs(da[s] - db[s]) <= 0.11, qPrintable(QString("%1 vs %2").arg(da[s]).arg(db[s])));
    }
    QFile md(dir_.filePath("light.md"));
    QVERIFY(md.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(md.readAll()), "# Body weight on real people\n\n" + a.out);
  }

  void aModelWithoutAMassIsAClearError() {
    const QString model = dir_.filePath("plain.mensura-model");
    const auto train = mensura::test::runCli(
        {"train", "--set", QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders", "--out", model, "--quiet"});
    QVERIFY2(train.exitCode == 0, qPrintable(train.err));
    const auto r = mensura::test::runCli({"bench", "--suite", "mass", "--ansur", ansur,
                                          "--model-female", model, "--model-male", model});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("has no body mass"), qPrintable(r.err));
  }
};

QTEST_GUILESS_MAIN(BenchMassTest)
#include "BenchMassTest.moc"
