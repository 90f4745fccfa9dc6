// The catalogue: unique names, every ANSUR-less or ISO-less entry deliberate, and ISO terms and
// aliases that can only be read one way: each names one entry or one left and right pair,
// never another entry's own name.
#include "core/model/BodyMeasurements.h"

#include <QtTest>

#include <set>

using namespace mensura;

namespace {
// "foot_length_left" -> "foot_length"; names without a side unchanged.
std::string withoutSide(const std::string& name) {
  for (const std::string side : {"_left", "_right"})
    if (name.ends_with(side)) return name.substr(0, name.size() - side.size());
  return name;
}
} // namespace

class BodyMeasurementsTest : public QObject {
  Q_OBJECT
private slots:
  void namesAreUniqueAndFound() {
    std::set<std::string> names;
    for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) {
      QVERIFY2(names.insert(info.name).second, info.name.c_str());
      QCOMPARE(findBodyMeasurement(info.name), &info);
      QCOMPARE(normalisedMeasurementName(info.name), info.name);
    }
    QVERIFY(!findBodyMeasurement("hip girth"));
  }

  void normalisesAsPeopleWrite() {
    QCOMPARE(normalisedMeasurementName("Inside-leg  length"), std::string("inside_leg_length"));
    QCOMPARE(normalisedMeasurementName("  hip girth (ISO) "), std::string("hip_girth_iso"));
    QCOMPARE(normalisedMeasurementName("--"), std::string());
  }

  void isoTermsNameOneEntryOrOnePair() {
    std::set<std::string> names;
    for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) names.insert(info.name);
    int terms = 0;
    for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) {
      std::vector<std::string> all = info.isoAliases;
      all.push_back(info.iso8559);
      all.push_back(info.iso7250);
      for (const std::string& term : all) {
        if (term.empty()) continue;
        ++terms;
        const std::string key = normalisedMeasurementName(term);
        QVERIFY2(!names.count(key) || key == info.name, term.c_str());
        const auto found = findByIsoName(term);
        QVERIFY2(!found.empty() && found.size() <= 2, term.c_str());
        QVERIFY(std::find(found.begin(), found.end(), &info) != found.end());
        if (found.size() == 2) // a left and right pair of one measurement
          QVERIFY2(found[0]->name != found[1]->name &&
                       withoutSide(found[0]->name) == withoutSide(found[1]->name),
                   term.c_str());
      }
    }
    QVERIFY(terms >= 30);
    // The examples.
    QCOMPARE(findByIsoName("hip girth").at(0)->name, std::string("buttock_circumference"));
    QCOMPARE(findByIsoName("inside leg length").at(0)->name, std::string("crotch_height"));
    QVERIFY(findByIsoName("").empty());
  }
};

QTEST_APPLESS_MAIN(BodyMeasurementsTest)
#include "BodyMeasurementsTest.moc"
