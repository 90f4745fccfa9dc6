// ANSUR II rows for the `meas` protocol, from the real files in ../shared/data/ansur2 (skipped
// when absent): the sex split follows the share, mapped measurements get plausible values in
// mm and unmapped ones stay unset, sources name file and row, draws repeat for a seed, and a set
// with no mapped measurement is refused.
#include "core/eval/AnsurSample.h"

#include "core/common/InputError.h"

#include <QtTest>

#include <filesystem>

using namespace mensura;
using namespace mensura::eval;

namespace {

const std::filesystem::path folder = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "ansur2";

MeasurementDefinition named(std::string name) {
  MeasurementDefinition m;
  m.name = std::move(name);
  m.label = m.name;
  m.shape = HeightDefinition{0, -1};
  return m;
}

} // namespace

class AnsurSampleTest : public QObject {
  Q_OBJECT
  MeasurementSet set_;

private slots:
  void initTestCase() {
    if (!std::filesystem::exists(folder / "ANSUR II MALE Public.csv"))
      QSKIP("ANSUR II is not in ../shared/data/ansur2");
    // stature and waist map through the catalogue; "toy_length" maps to nothing.
    set_.measurements = {named("stature"), named("toy_length"), named("waist_circumference")};
  }

  void rowsFollowTheSexShareAndMap() {
    QCOMPARE(ansurMapped(set_), (std::vector<bool>{true, false, true}));
    const std::vector<AnsurSample> rows = sampleAnsurRows(folder, set_, 0.25, 40, 7);
    QCOMPARE(rows.size(), std::size_t(40));
    int women = 0;
    for (const AnsurSample& r : rows) {
      women += r.sex == "female";
      QVERIFY(r.sex == "female" || r.sex == "male");
      QVERIFY2(r.source.find(r.sex == "female" ? "FEMALE" : "MALE") != std::string::npos &&
                   r.source.find("row ") != std::string::npos,
               r.source.c_str());
      QCOMPARE(r.targets.size(), std::size_t(3));
      QVERIFY(r.targets[0] && *r.targets[0] > 1300.0 && *r.targets[0] < 2200.0); // stature, mm
      QVERIFY(!r.targets[1]);
      QVERIFY(r.targets[2] && *r.targets[2] > 500.0 && *r.targets[2] < 1600.0); // waist, mm
    }
    QCOMPARE(women, 10);
    const std::vector<AnsurSample> again = sampleAnsurRows(folder, set_, 0.25, 40, 7);
    for (std::size_t i = 0; i < rows.size(); ++i)
      QCOMPARE(again[i].source, rows[i].source);
    QVERIFY(sampleAnsurRows(folder, set_, 0.25, 40, 8)[0].source != rows[0].source ||
            sampleAnsurRows(folder, set_, 0.25, 40, 8)[1].source != rows[1].source);
  }

  void refusesUnmappedSetsAndMissingFolders() {
    MeasurementSet none;
    none.measurements = {named("toy_length")};
    QVERIFY_THROWS_EXCEPTION(InputError, sampleAnsurRows(folder, none, 0.5, 4, 1));
    QVERIFY_THROWS_EXCEPTION(InputError, sampleAnsurRows(folder / "missing", set_, 0.5, 4, 1));
  }
};

QTEST_APPLESS_MAIN(AnsurSampleTest)
#include "AnsurSampleTest.moc"
