// The ANSUR II statistics embedded for the built-in population against the same statistics
// recomputed from the public CSVs. Skips when ../shared/data/ansur2 is absent.
#include "core/population/AnsurStatistics.h"

#include <Eigen/Cholesky>
#include <QtTest>

#include <cmath>

using namespace mensura;

namespace {
const std::filesystem::path ansurDir = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "ansur2";
}

class SynthAnsurStatisticsTest : public QObject {
  Q_OBJECT
private slots:
  void embeddedMatchTheCsvs_data() {
    QTest::addColumn<int>("sex");
    QTest::newRow("female") << int(Sex::Female);
    QTest::newRow("male") << int(Sex::Male);
  }
  void embeddedMatchTheCsvs() {
    QFETCH(int, sex);
    const char* file = Sex(sex) == Sex::Male ? "ANSUR II MALE Public.csv" : "ANSUR II FEMALE Public.csv";
    if (!std::filesystem::exists(ansurDir / file))
      QSKIP(qPrintable(QString("ANSUR II not found at %1 (MENSURA_SHARED_DATA_DIR)")
                           .arg(QString::fromStdString(ansurDir.string()))));
    const AnsurStatistics computed = computeAnsurStatistics(ansurDir / file);
    const AnsurStatistics& embedded = embeddedAnsurStatistics(Sex(sex));
    QCOMPARE(embedded.count, computed.count);
    QCOMPARE(embedded.columns, computed.columns);
    for (Eigen::Index c = 0; c < computed.mean.size(); ++c) {
      // The table prints 2 decimals for means, 3 for SDs and 4 for correlations.
      QVERIFY2(std::abs(embedded.mean[c] - computed.mean[c]) <= 0.0051, computed.columns[std::size_t(c)].c_str());
      QVERIFY2(std::abs(embedded.sd[c] - computed.sd[c]) <= 0.00051, computed.columns[std::size_t(c)].c_str());
    }
    QVERIFY((embedded.correlation - computed.correlation).cwiseAbs().maxCoeff() <= 0.000051);
  }

  void knownValues() {
    // ANSUR II's published summary (Gordon et al. 2014): mean stature 1756 mm for men, 1629 mm
    // for women; the correlation matrices are positive definite with a unit diagonal.
    QCOMPARE(std::lround(embeddedAnsurStatistics(Sex::Male).mean[0]), 1756L);
    QCOMPARE(std::lround(embeddedAnsurStatistics(Sex::Female).mean[0]), 1628L);
    for (Sex sex : {Sex::Female, Sex::Male}) {
      const AnsurStatistics& s = embeddedAnsurStatistics(sex);
      QVERIFY((s.correlation.diagonal().array() == 1.0).all());
      QVERIFY((s.correlation - s.correlation.transpose()).cwiseAbs().maxCoeff() == 0.0);
      const Eigen::LLT<Eigen::MatrixXd> llt(s.correlation);
      QCOMPARE(llt.info(), Eigen::Success);
      QCOMPARE(s.column("stature"), 0);
      QCOMPARE(s.column("no such column"), -1);
    }
  }
};

QTEST_GUILESS_MAIN(SynthAnsurStatisticsTest)
#include "SynthAnsurStatisticsTest.moc"
