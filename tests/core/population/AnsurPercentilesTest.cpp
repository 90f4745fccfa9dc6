// The embedded ANSUR II percentiles against the public CSVs (skips when ../shared/data/ansur2 is
// absent): every tabled percentile is the one recomputed from the rows, the share of rows below
// a value is the percentile the table gives it, a value at the mean stature is about P50, and
// quantile and percentile invert each other.
#include "core/population/AnsurPercentiles.h"

#include "core/io/CsvTable.h"
#include "core/population/AnsurStatistics.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace mensura;

namespace {
const std::filesystem::path ansurDir = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "ansur2";

// The column's values of one or both CSVs (weight in kg).
std::vector<double> columnValues(AnsurGroup group, const std::string& column) {
  std::vector<double> values;
  for (const char* file : {"ANSUR II FEMALE Public.csv", "ANSUR II MALE Public.csv"}) {
    const bool female = std::string(file).find("FEMALE") != std::string::npos;
    if ((group == AnsurGroup::Female && !female) || (group == AnsurGroup::Male && female)) continue;
    const CsvTable table = CsvTable::read(ansurDir / file);
    const std::size_t c = *table.findColumn(column);
    for (std::size_t r = 0; r < table.rowCount(); ++r)
      values.push_back(table.number(r, c) * (column == "weightkg" ? 0.1 : 1.0));
  }
  std::sort(values.begin(), values.end());
  return values;
}

bool haveAnsur() {
  return std::filesystem::exists(ansurDir / "ANSUR II FEMALE Public.csv") &&
         std::filesystem::exists(ansurDir / "ANSUR II MALE Public.csv");
}
} // namespace

class AnsurPercentilesTest : public QObject {
  Q_OBJECT
private slots:
  void tableMatchesTheCsvs_data() {
    QTest::addColumn<int>("group");
    QTest::newRow("female") << int(AnsurGroup::Female);
    QTest::newRow("male") << int(AnsurGroup::Male);
    QTest::newRow("mixed") << int(AnsurGroup::Mixed);
  }
  void tableMatchesTheCsvs() {
    if (!haveAnsur()) QSKIP("ANSUR II not found in MENSURA_SHARED_DATA_DIR/ansur2");
    QFETCH(int, group);
    const AnsurGroup g = AnsurGroup(group);
    for (const std::string& column : ansurPercentileColumns()) {
      const std::vector<double> v = columnValues(g, column);
      QCOMPARE(int(v.size()), ansurPercentileCount(g));
      QCOMPARE(*ansurQuantile(g, column, 0), v.front());
      QCOMPARE(*ansurQuantile(g, column, 100), v.back());
      // The share of subjects strictly below a value and at or below it bracket its percentile
      // (within a percent: the table interpolates between whole percentiles).
      for (const double p : {5.0, 25.0, 50.0, 72.0, 95.0}) {
        const double value = *ansurQuantile(g, column, p);
        const double below = 100.0 * double(std::lower_bound(v.begin(), v.end(), value) - v.begin()) / double(v.size());
        const double atOrBelow = 100.0 * double(std::upper_bound(v.begin(), v.end(), value) - v.begin()) / double(v.size());
        QVERIFY2(below - 1.0 <= p && p <= atOrBelow + 1.0,
                 qPrintable(QString("%1 P%2 = %3: %4..%5 %% of rows below")
                                .arg(column.c_str()).arg(p).arg(value).arg(below).arg(atOrBelow)));
      }
    }
  }

  void theMeanStatureIsAboutTheMedian() {
    for (const Sex sex : {Sex::Female, Sex::Male}) {
      const double mean = embeddedAnsurStatistics(sex).mean[0]; // stature
      const double p = *ansurPercentile(sex == Sex::Female ? AnsurGroup::Female : AnsurGroup::Male,
                                        "stature", mean);
      QVERIFY2(std::abs(p - 50.0) <= 2.0, qPrintable(QString::number(p)));
    }
  }

  void quantileAndPercentileInvertEachOther() {
    for (const AnsurGroup g : {AnsurGroup::Female, AnsurGroup::Male, AnsurGroup::Mixed})
      for (const double p : {2.5, 10.0, 50.0, 90.0, 97.5}) {
        const double value = *ansurQuantile(g, "buttockcircumference", p);
        QVERIFY(std::abs(*ansurPercentile(g, "buttockcircumference", value) - p) < 1.0);
      }
    // Beyond the extremes: P0 and P100; quantiles are clamped.
    QCOMPARE(*ansurPercentile(AnsurGroup::Male, "stature", 100.0), 0.0);
    QCOMPARE(*ansurPercentile(AnsurGroup::Male, "stature", 3000.0), 100.0);
    QCOMPARE(*ansurQuantile(AnsurGroup::Male, "stature", 150.0), *ansurQuantile(AnsurGroup::Male, "stature", 100.0));
    // Men are taller and heavier: the female median man is far up the women's distribution.
    const double manMedian = *ansurQuantile(AnsurGroup::Male, "stature", 50);
    QVERIFY(*ansurPercentile(AnsurGroup::Female, "stature", manMedian) > 90.0);
    QVERIFY(*ansurQuantile(AnsurGroup::Male, "weightkg", 50) > *ansurQuantile(AnsurGroup::Female, "weightkg", 50));
    QVERIFY(*ansurQuantile(AnsurGroup::Female, "weightkg", 50) > 40.0); // kg, not 0.1 kg
    QVERIFY(!ansurPercentile(AnsurGroup::Male, "no such column", 1.0));
    QVERIFY(!hasAnsurPercentiles("no such column"));
  }
};

QTEST_APPLESS_MAIN(AnsurPercentilesTest)
#include "AnsurPercentilesTest.moc"
