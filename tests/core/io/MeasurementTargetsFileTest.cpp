// Targets files (core/io/MeasurementTargetsFile): measurement names, and the ISO 8559-1 /
// ISO 7250-1 names of the catalogue in any case and spacing, converted to mm; a term for both
// sides sets both; the same measurement given twice, under two names, is refused with the line.
// CSV rows: a table none of whose columns is a measurement of the model is refused, naming the
// columns expected, before any row would give the mean body; blank cells stay unset.
#include "core/io/MeasurementTargetsFile.h"

#include "core/common/InputError.h"
#include "core/io/CsvTable.h"
#include "core/io/Json.h"

#include <QtTest>

using namespace mensura;

namespace {

MeasurementSet namesOnly(std::initializer_list<const char*> names) {
  MeasurementSet set;
  for (const char* name : names) {
    MeasurementDefinition m;
    m.name = name;
    set.measurements.push_back(m);
  }
  return set;
}

Targets parse(const std::string& text, const MeasurementSet& set) {
  return parseMeasurementTargets(parseJson(text, "t.json"), set);
}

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
  const MeasurementSet set_ = namesOnly({"stature", "crotch_height", "foot_length_left",
                                         "foot_length_right", "buttock_circumference"});

private slots:
  void readsNamesInTheGivenUnit() {
    const Targets t = parse(R"({"units": "cm", "values": {"stature": 175.5}})", set_);
    QCOMPARE(t.size(), std::size_t{5});
    QCOMPARE(t[0].value(), 1755.0);
    QVERIFY(!t[1] && !t[4]);
  }

  void acceptsIsoNamesInAnyCaseAndSpacing() {
    const Targets t = parse(R"({"units": "mm", "values": {"Hip girth": 1000,
                               "inside-leg length": 790, "BODY_HEIGHT": 1700}})",
                            set_);
    QCOMPARE(t[4].value(), 1000.0); // ISO 8559-1 hip girth = buttock circumference
    QCOMPARE(t[1].value(), 790.0);  // inside leg length = crotch height
    QCOMPARE(t[0].value(), 1700.0);
    // ISO 7250-1's term for the crotch height too.
    QCOMPARE(parse(R"({"units": "mm", "values": {"crotch height": 800}})", set_)[1].value(), 800.0);
  }

  void aTermForBothSidesSetsBoth() {
    const Targets t = parse(R"({"units": "mm", "values": {"foot length": 265}})", set_);
    QCOMPARE(t[2].value(), 265.0);
    QCOMPARE(t[3].value(), 265.0);
  }

  void refusesAMeasurementGivenTwice() {
    try {
      parse("{\"units\": \"mm\",\n \"values\": {\"buttock_circumference\": 1000,\n"
            " \"hip girth\": 990}}",
            set_);
      QFAIL("no error");
    } catch (const InputError& e) {
      const QString message = e.what();
      QVERIFY2(message.contains("t.json") && message.contains("buttock_circumference") &&
                   message.contains("set already"),
               qPrintable(message));
      QCOMPARE(e.line().value_or(-1), 3L);
    }
  }

  // measure --json's layout and a design's read as targets: scan -> measure -> predict.
  void readsWhatMeasureWritesAndADesign() {
    const auto measured = parseJson(
        R"({"units": "mm", "measurements": {"stature": 1712.5, "crotch_height": null}})", "m.json");
    QVERIFY(isMeasurementTargets(measured));
    const Targets t = parseMeasurementTargets(measured, set_);
    QCOMPARE(t[0].value(), 1712.5);
    QVERIFY(!t[1]); // null: measure could not measure it

    const auto design = parseJson(R"({"format": "mensura-design", "version": 1, "unit": "in",
        "parameters": {"l": 3}, "targets": {"stature": 1800, "hip girth": 1010}})", "d.json");
    QVERIFY(!isMeasurementTargets(design));
    const Targets d = parseMeasurementTargets(design, set_);
    QCOMPARE(d[0].value(), 1800.0); // a design's targets are mm whatever its display unit
    QCOMPARE(d[4].value(), 1010.0);
  }

  void refusesTwoLayoutsAtOnceAndOtherFormats() {
    const auto message = [&](const std::string& text) {
      try {
        parse(text, set_);
      } catch (const InputError& e) {
        return QString(e.what());
      }
      return QString();
    };
    QVERIFY(message(R"({"units": "mm", "values": {}, "measurements": {}})").contains("both"));
    QVERIFY(message(R"({"units": "mm"})").contains("has no \"values\""));
    QVERIFY(message(R"({"format": "mensura-report", "targets": {}})").contains("mensura-design"));
    QVERIFY(message(R"({"units": "mm", "targets": {"stature": 1}})").contains("targets"));
  }

  void unknownNamesPointToTheCatalogue() {
    try {
      parse(R"({"units": "mm", "values": {"shoe size": 42}})", set_);
      QFAIL("no error");
    } catch (const InputError& e) {
      const QString message = e.what();
      QVERIFY2(message.contains("valid names: stature, crotch_height") &&
                   message.contains("mensura-cli measurements"),
               qPrintable(message));
    }
    // An ISO term of a measurement this model does not have is unknown here too.
    QVERIFY_THROWS_EXCEPTION(InputError,
                             parse(R"({"units": "mm", "values": {"neck girth": 380}})", set_));
  }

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

  // A body mass is in kg: ANSUR II's weightkg (0.1 kg) is converted, a targets file's units
  // apply to lengths only, and an absurd mass is refused in kg.
  void aBodyMassIsInKilograms() {
    MeasurementSet set = twoMeasurements();
    MeasurementDefinition mass;
    mass.name = "body_mass";
    mass.ansurColumn = "weightkg";
    mass.shape = MassDefinition{1000.0};
    set.measurements.push_back(mass);
    const int m = int(set.measurements.size()) - 1;
    const Targets row =
        targetsFromCsvRow(CsvTable::parse("stature,weightkg\n1755,657\n", "t.csv"), 0, set);
    QCOMPARE(row[std::size_t(m)], std::optional<double>(65.7));
    const Targets file =
        parse(R"({"units": "cm", "values": {"stature": 175.5, "weight": 65.7}})", set);
    QCOMPARE(file[0], std::optional<double>(1755.0));
    QCOMPARE(file[std::size_t(m)], std::optional<double>(65.7)); // an alias, not in cm
    try {
      parse(R"({"units": "mm", "values": {"body_mass": 6570}})", set);
      QFAIL("no exception");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("6570 kg, more than 1000 kg"), e.what());
    }
  }

  // ANSUR II's Gender column chooses a model of that sex; a targets file may say "sex".
  void sexFromTheGenderColumnAndTheTargetsFile() {
    const CsvTable table =
        CsvTable::parse("subjectid,Gender,stature\n1,Female,1600\n2, male ,1800\n3,,1700\n"
                        "4,F,1650\n5,Other,1700\n",
                        "t.csv");
    QCOMPARE(sexOfCsvRow(table, 0), std::string("female"));
    QCOMPARE(sexOfCsvRow(table, 1), std::string("male"));
    QCOMPARE(sexOfCsvRow(table, 2), std::string()); // blank: not known
    QCOMPARE(sexOfCsvRow(table, 3), std::string("female"));
    try {
      sexOfCsvRow(table, 4);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("t.csv:6") && QString(e.what()).contains("'Other'"),
               e.what());
    }
    QCOMPARE(sexOfCsvRow(CsvTable::parse("stature\n1700\n", "t.csv"), 0), std::string());

    const MeasurementSet set = namesOnly({"stature"});
    const auto doc = [](const std::string& text) { return parseJson(text, "t.json"); };
    QCOMPARE(sexOfTargets(doc(R"({"units": "mm", "sex": "male", "values": {}})")),
             std::string("male"));
    QCOMPARE(sexOfTargets(doc(R"({"units": "mm", "values": {}})")), std::string());
    QCOMPARE(parse(R"({"units": "mm", "sex": "female", "values": {"stature": 1600}})", set)[0]
                 .value(),
             1600.0);
    QVERIFY_THROWS_EXCEPTION(InputError,
                             parse(R"({"units": "mm", "sex": "woman", "values": {}})", set));
  }
};

QTEST_APPLESS_MAIN(MeasurementTargetsFileTest)
#include "MeasurementTargetsFileTest.moc"
