// Targets from CSV rows (core/io/MeasurementTargetsFile): a table none of whose columns is a
// measurement of the model is refused, naming the columns expected, before any row would give
// the mean body; blank cells stay unset; a row's values go to their measurements.
#include "core/io/MeasurementTargetsFile.h"

#include "core/common/InputError.h"

#include <QtTest>

using namespace mensura;

namespace {

MeasurementSet twoMeasurements() {
  MeasurementSet set;
  MeasurementDefinition stature;
  stature.name = "stature";
  stature.ansurColumn = "stature";
  stature.shape = HeightDefinition{0, -1};
  MeasurementDefinition waist;
  waist.name = "waist";
  waist.ansurColumn = "waistcircumference";
  waist.shape = HeightDefinition{1, -1};
  MeasurementDefinition unmapped;
  unmapped.name = "private_length"; // no ANSUR column: never looked for in a table
  unmapped.shape = HeightDefinition{2, -1};
  set.measurements = {stature, waist, unmapped};
  return set;
}

QString columnsError(const std::string& csv) {
  try {
    requireMeasurementColumns(CsvTable::parse(csv, "t.csv"), twoMeasurements());
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

class MeasurementTargetsFileTest : public QObject {
  Q_OBJECT
private slots:
  void aTableNeedsOneMeasurementColumn() {
    QCOMPARE(columnsError("subjectid,WaistCircumference\n1,800\n"), QString());
    QCOMPARE(columnsError("id,height_cm\n1,175\n"),
             QString("t.csv:1: no column holds a measurement of this model (the header has "
                     "'id', 'height_cm'); expected one or more of the ANSUR II columns: "
                     "stature, waistcircumference"));
    QVERIFY(columnsError("subjectid;stature\n1;1755\n")
                .contains("it is one column: are the cells separated by ';' instead of commas?"));
    QVERIFY(columnsError("subjectid\tstature\n1\t1755\n").contains("separated by '\\t'"));
    QVERIFY(columnsError("1,1755\n2,1650\n").contains("it looks like data: the first row must "
                                                      "name the columns"));
  }

  void rowsGiveTheirMeasurements() {
    const CsvTable table = CsvTable::parse("stature,waistcircumference\n1755, \n", "t.csv");
    const Targets t = targetsFromCsvRow(table, 0, twoMeasurements());
    QCOMPARE(t.size(), std::size_t{3});
    QCOMPARE(t[0], std::optional<double>(1755.0));
    QVERIFY(!t[1]); // blank: not measured, inferred
    QVERIFY(!t[2]);
  }
};

QTEST_APPLESS_MAIN(MeasurementTargetsFileTest)
#include "MeasurementTargetsFileTest.moc"
