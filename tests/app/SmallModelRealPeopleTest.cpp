// Runs the real mensura-cli binary as the real-people spot check does: a small model (80
// synthetic bodies of one sex, low resolution, seed 7), then ANSUR II rows that once came out
// broken through it, every mapped measurement given. The known answer: each row meets every
// given length and girth within the spot check's 10 mm, the weight within 1.5 % (where the
// lengths and girths cannot have the weight too, it yields: row 70's by 1.3 %), and passes every
// plausibility check.
//   - women row 70: stage 1 folded the skull into the nape; part of its step left stature 29 mm.
//   - men row 336: stage 2 pulled a fin at the hip and stopped 22 mm short of the buttock girth.
//   - men row 1397: from stage 1 every weight broke the body; the buttock stayed 15 mm short.
//   - men row 20: feature analysis put a thigh into the hanging hand (79 triangle pairs), and
//     every stage after kept it.
#include "tests/app/CliRun.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {
const QString ansur = QString(MENSURA_SHARED_DATA_DIR) + "/ansur2";
}

class SmallModelRealPeopleTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString smallModel(const QString& sex) {
    const QString set = dir_.filePath("set-" + sex), model = set + ".mensura-model";
    const auto synth = mensura::test::runCli({"synth", "--out", set, "--subjects", "80", "--seed",
                                              "7", "--resolution", "low", "--sex", sex},
                                             300000);
    if (synth.exitCode != 0) return {};
    const auto train = mensura::test::runCli({"train", "--set", set, "--out", model, "--quiet"});
    return train.exitCode == 0 ? model : QString();
  }

  void checkRow(const QString& model, const QString& sex, int row) {
    const QString csv = ansur + "/ANSUR II " + sex.toUpper() + " Public.csv";
    const QString report = dir_.filePath(QString("%1-%2.json").arg(sex).arg(row));
    const auto r = mensura::test::runCli({"predict", "--model", model, "--csv", csv, "--row",
                                          QString::number(row), "--out",
                                          dir_.filePath("body.ply"), "--report", report, "--quiet"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QFile file(report);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    int given = 0;
    for (const QJsonValue m : json["measurements"].toArray()) {
      if (m["source"].toString() == "inferred") continue;
      ++given;
      const double limit = m["kind"].toString() == "mass" ? 0.015 * m["target"].toDouble() : 10.0;
      QVERIFY2(std::abs(m["error"].toDouble()) <= limit,
               qPrintable(QString("%1 row %2: %3 off by %4").arg(sex).arg(row)
                              .arg(m["name"].toString()).arg(m["error"].toDouble())));
    }
    QVERIFY(given >= 20);
    QVERIFY2(json["plausibility"]["plausible"].toBool(),
             qPrintable(QJsonDocument(json["plausibility"].toObject()).toJson()));
  }

private slots:
  void initTestCase() {
    if (!QFile::exists(ansur + "/ANSUR II FEMALE Public.csv"))
      QSKIP(qPrintable("no ANSUR II data in " + ansur));
  }

  void women() {
    const QString model = smallModel("female");
    QVERIFY(!model.isEmpty());
    checkRow(model, "female", 70);
  }

  void men() {
    const QString model = smallModel("male");
    QVERIFY(!model.isEmpty());
    checkRow(model, "male", 336);
    checkRow(model, "male", 1397);
    checkRow(model, "male", 20);
  }
};

QTEST_GUILESS_MAIN(SmallModelRealPeopleTest)
#include "SmallModelRealPeopleTest.moc"
