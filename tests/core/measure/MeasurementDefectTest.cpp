// describe(MeasurementDefect): every defect has its own phrase for reports, and None says so.
#include "core/measure/MeasurementDefect.h"

#include <QtTest>

#include <set>
#include <string>

using namespace mensura;

class MeasurementDefectTest : public QObject {
  Q_OBJECT
private slots:
  void everyDefectHasItsOwnPhrase() {
    QCOMPARE(std::string(describe(MeasurementDefect::None)), std::string("none"));
    std::set<std::string> phrases;
    for (const MeasurementDefect d : {MeasurementDefect::NoSlice, MeasurementDefect::OpenChain,
                                      MeasurementDefect::SeveralLoops, MeasurementDefect::MissesPoint}) {
      const std::string phrase = describe(d);
      QVERIFY2(phrase.find("body part") != std::string::npos, phrase.c_str()); // says what is wrong
      phrases.insert(phrase);
    }
    QCOMPARE(phrases.size(), std::size_t(4));
    QCOMPARE(std::string(describe(MeasurementDefect::OpenChain)),
             std::string("the plane leaves the body part (open slice)"));
  }
};

QTEST_APPLESS_MAIN(MeasurementDefectTest)
#include "MeasurementDefectTest.moc"
