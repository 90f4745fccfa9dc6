#include "core/io/CsvTable.h"

#include "core/common/InputError.h"

#include <QtTest>

#include <filesystem>

using namespace mensura;

namespace {
QString parseError(std::string_view text) {
  try {
    CsvTable::parse(text, "in.csv");
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString numberError(const CsvTable& table, std::size_t row, std::size_t column) {
  try {
    table.number(row, column);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

const std::filesystem::path ansurDir = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "ansur2";
} // namespace

class CsvTableTest : public QObject {
  Q_OBJECT
private slots:
  void readsHeaderAndCells() {
    const CsvTable t =
        CsvTable::parse("id,stature,weightkg\nA1,1756,855\nA2,1628.5,601\n", "in.csv");
    QCOMPARE(t.columnCount(), std::size_t{3});
    QCOMPARE(t.rowCount(), std::size_t{2});
    QCOMPARE(t.header()[1], std::string("stature"));
    QCOMPARE(t.cell(1, 0), std::string("A2"));
    QCOMPARE(t.number(1, 1), 1628.5);
    QCOMPARE(t.line(0), 2L);
    QCOMPARE(t.line(1), 3L);
  }

  void acceptsCrlfNoFinalNewlineAndBlankLines() {
    const CsvTable t = CsvTable::parse("a,b\r\n1,2\r\n\r\n3,4", "in.csv");
    QCOMPARE(t.rowCount(), std::size_t{2});
    QCOMPARE(t.cell(0, 1), std::string("2"));
    QCOMPARE(t.cell(1, 1), std::string("4"));
    QCOMPARE(t.line(1), 4L);
  }

  void readsQuotedCells() {
    const CsvTable t = CsvTable::parse(
        "name,note,value\n\"Smith, J\",\"say \"\"hi\"\"\",1\n\"two\nlines\",\"\",2\nlast,x,3\n",
        "in.csv");
    QCOMPARE(t.rowCount(), std::size_t{3});
    QCOMPARE(t.cell(0, 0), std::string("Smith, J"));
    QCOMPARE(t.cell(0, 1), std::string("say \"hi\""));
    QCOMPARE(t.cell(1, 0), std::string("two\nlines"));
    QCOMPARE(t.cell(1, 1), std::string());
    QCOMPARE(t.line(2), 5L); // the quoted line break moved the next row down a line
  }

  void findsColumnsIgnoringCase() {
    const CsvTable t = CsvTable::parse("SubjectId, Stature ,Age\n1,1700,30\n", "in.csv");
    QCOMPARE(t.findColumn("subjectid").value(), std::size_t{0});
    QCOMPARE(t.findColumn("STATURE").value(), std::size_t{1});
    QCOMPARE(t.column("age"), std::size_t{2});
    QVERIFY(!t.findColumn("weight"));
    try {
      t.column("weight");
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(QString(e.what()), QString("in.csv:1: has no column \"weight\""));
    }
  }

  void convertsLatin1ToUtf8() {
    const CsvTable t = CsvTable::parse("id,ethnicity\n1,M\xE9tis Creole\n", "in.csv");
    QCOMPARE(t.cell(0, 1), std::string("M\xC3\xA9tis Creole"));
    // Valid UTF-8 is kept as it is, and a byte order mark is skipped.
    const CsvTable u = CsvTable::parse("\xEF\xBB\xBFid,ethnicity\n1,M\xC3\xA9tis\n", "in.csv");
    QCOMPARE(u.header()[0], std::string("id"));
    QCOMPARE(u.cell(0, 1), std::string("M\xC3\xA9tis"));
  }

  void numbersNameFileLineAndColumn() {
    const CsvTable t =
        CsvTable::parse("id,stature\n1,1700\n2,\n3,tall\n4,nan\n5, +1650 \n6,1e3\n", "ansur.csv");
    QCOMPARE(numberError(t, 0, 1), QString());
    QCOMPARE(numberError(t, 1, 1),
             QString("ansur.csv:3: column \"stature\": the cell is empty, expected a number"));
    QCOMPARE(numberError(t, 2, 1),
             QString("ansur.csv:4: column \"stature\": \"tall\" is not a number"));
    QCOMPARE(numberError(t, 3, 1),
             QString("ansur.csv:5: column \"stature\": \"nan\" is not a number"));
    QCOMPARE(t.number(4, 1), 1650.0);
    QCOMPARE(t.number(5, 1), 1000.0);
  }

  void rejectsMalformedTables_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << ""
                           << "in.csv: is empty, expected a header row";
    QTest::newRow("only blank lines") << "\n\n"
                                      << "in.csv: is empty, expected a header row";
    QTest::newRow("short row") << "a,b,c\n1,2,3\n4,5\n"
                               << "in.csv:3: has 2 cells, the header has 3";
    QTest::newRow("long row") << "a,b\n1,2,3\n"
                              << "in.csv:2: has 3 cells, the header has 2";
    QTest::newRow("unclosed quote") << "a,b\n1,\"open\n2,3\n"
                                    << "in.csv:2: a quoted cell is never closed";
    QTest::newRow("stray quote")
        << "a,b\n1,5'10\"\n"
        << "in.csv:2: a double quote inside an unquoted cell (quote the whole cell)";
    QTest::newRow("text after quote") << "a,b\n\"x\"y,2\n"
                                      << "in.csv:2: text after the closing quote of a cell";
    QTest::newRow("unnamed column") << "a,,c\n1,2,3\n"
                                    << "in.csv:1: column 2 has no name";
    QTest::newRow("repeated column") << "Stature,x,stature\n1,2,3\n"
                                     << "in.csv:1: column name \"stature\" appears twice";
  }
  void rejectsMalformedTables() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(parseError(text.toStdString()), message);
  }

  // Text a spreadsheet saves as "Unicode" and other binary data: refused in a whole message.
  void refusesUtf16AndNulBytes() {
    QCOMPARE(parseError(std::string("\xFF\xFEs\0t\0\n\0", 8)),
             QString("in.csv: is UTF-16 text; save it as UTF-8 CSV (comma separated)"));
    QCOMPARE(parseError(std::string("s\0t\0", 4)),
             QString("in.csv: is UTF-16 text; save it as UTF-8 CSV (comma separated)"));
    const QString nul = parseError(std::string("id,stature\n1,17\0" "55\n", 17));
    QCOMPARE(nul, QString("in.csv:2: has a NUL byte (byte 15): not a text CSV file"));
  }

  void enforcesSizeLimit() {
    Limits limits;
    limits.maxFileBytes = 8;
    QVERIFY_THROWS_EXCEPTION(InputError, CsvTable::parse("a,b\n1,2\n3,4\n", "in.csv", limits));
  }

  void readsAnsurMale() {
    const std::filesystem::path file = ansurDir / "ANSUR II MALE Public.csv";
    if (!std::filesystem::exists(file)) QSKIP("ANSUR II data not found at ../shared/data/ansur2");
    const CsvTable t = CsvTable::read(file);
    QCOMPARE(t.rowCount(), std::size_t{4082});
    QCOMPARE(t.columnCount(), std::size_t{108});
    QCOMPARE(t.column("SubjectID"), std::size_t{0}); // spelled "subjectid" in this file
    const std::size_t stature = t.column("stature");
    double sum = 0.0, low = 1e9, high = 0.0;
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
      const double s = t.number(r, stature);
      sum += s;
      low = std::min(low, s);
      high = std::max(high, s);
    }
    // PROVENANCE.md: stature M 1491-1993, mean 1756.2 mm.
    QCOMPARE(low, 1491.0);
    QCOMPARE(high, 1993.0);
    QVERIFY(std::abs(sum / t.rowCount() - 1756.2) < 0.05);
    // The one Latin-1 byte came through as UTF-8.
    const std::size_t ethnicity = t.column("Ethnicity");
    bool found = false;
    for (std::size_t r = 0; r < t.rowCount(); ++r)
      found |= t.cell(r, ethnicity).find("M\xC3\xA9tis") != std::string::npos;
    QVERIFY(found);
  }

  void readsAnsurFemale() {
    const std::filesystem::path file = ansurDir / "ANSUR II FEMALE Public.csv";
    if (!std::filesystem::exists(file)) QSKIP("ANSUR II data not found at ../shared/data/ansur2");
    const CsvTable t = CsvTable::read(file);
    QCOMPARE(t.rowCount(), std::size_t{1986});
    QCOMPARE(t.column("subjectid"), std::size_t{0}); // spelled "SubjectId" in this file
    const std::size_t stature = t.column("stature");
    double sum = 0.0;
    for (std::size_t r = 0; r < t.rowCount(); ++r)
      sum += t.number(r, stature);
    QVERIFY(std::abs(sum / t.rowCount() - 1628.5) < 0.05);
  }

  void reportsMissingFile() {
    try {
      CsvTable::read("/nonexistent/ansur.csv");
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(QString(e.what()), QString("/nonexistent/ansur.csv: file not found"));
    }
  }
};

QTEST_APPLESS_MAIN(CsvTableTest)
#include "CsvTableTest.moc"
